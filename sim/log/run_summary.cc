#include "sim/log/run_summary.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/version.h"
#include "sim/model/mujoco_model.h"

namespace vmsim {

namespace {

using json = nlohmann::ordered_json;

json jsonNumber(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// status, provenance, the controller's choices.
void putProvenance(const Config& c, const RunResult& r, json* j) {
  (*j)["status"] = toString(r.status);
  (*j)["reason"] = r.reason;
  (*j)["config"] = c.source;
  (*j)["overrides"] = c.overrides;
  (*j)["effective_config"] = "config.effective.yaml";
  (*j)["vmsim_version"] = buildVersion();
  (*j)["mujoco_version"] = mujocoVersion();
  (*j)["mode"] = toString(c.sim.mode);
  (*j)["task"] = toString(c.task);
  (*j)["method"] = toString(c.controller.method);
  (*j)["gain"] = c.controller.gain;
  (*j)["feedforward"] = c.controller.feedforward;
  (*j)["open_loop"] = c.controller.open_loop;
  (*j)["dofs"] = r.dof_names;
}

void putMetrics(const Config& c, const RunResult& r, json* j) {
  const TrackingSummary& m = r.metrics;
  (*j)["rms_position_error_m"] = jsonNumber(m.rms_position_error);
  (*j)["max_position_error_m"] = jsonNumber(m.max_position_error);
  (*j)["final_position_error_m"] = jsonNumber(m.final_position_error);
  (*j)["rms_orientation_error_rad"] = jsonNumber(m.rms_orientation_error);
  (*j)["settle_time_s"] = jsonNumber(m.settle_time);
  (*j)["settle_threshold_m"] = c.settle_threshold;
  (*j)["peak_speed"] = jsonNumber(m.peak_speed);
  (*j)["min_sigma_min"] = jsonNumber(m.min_sigma_min);
  (*j)["saturated_ticks"] = m.saturated_ticks;
  (*j)["degraded_ticks"] = m.degraded_ticks;
  (*j)["control_ticks"] = m.ticks;
  (*j)["physics_steps"] = r.physics_steps;
  (*j)["sim_time_s"] = r.sim_time;
  (*j)["wall_time_s"] = r.wall_time;
}

// What the run took from the model: end effector, uncontrolled joints, keyframe, drive.
void putModelUse(const ModelUse& u, json* j) {
  if (u.end_effector.rfind("site", 0) != 0) (*j)["end_effector"] = u.end_effector;
  if (!u.uncontrolled.empty()) (*j)["uncontrolled_joints"] = u.uncontrolled;
  if (!u.keyframe.empty()) (*j)["initial_state"] = {{"keyframe", u.keyframe}, {"source", u.keyframe_source}};
  if (!u.dynamic) return;
  json drive;
  drive["requested"] = u.drive_requested;
  drive["used"] = u.drive_used;
  if (!u.drive_actuators.empty()) drive["actuators"] = u.drive_actuators;
  if (!u.switched_off.empty()) drive["switched_off"] = u.switched_off;
  if (!u.held.empty()) drive["held_at_initial_ctrl"] = u.held;
  (*j)["drive"] = drive;
}

// The stack's per-task errors and the range guarantee.
void putTasks(const Config& c, const RunResult& r, json* j) {
  if (!r.tasks.empty()) {
    (*j)["priority"] = toString(c.controller.priority);
    json tasks = json::array();
    for (const TaskErrorSummary& t : r.tasks) {
      json e;
      e["name"] = t.name;
      e["rms_error"] = jsonNumber(t.rms_error);
      e["final_error"] = jsonNumber(t.final_error);
      tasks.push_back(e);
    }
    (*j)["tasks"] = tasks;  // priority order; error norms in each task's units (docs/task_priority.md)
  }
  if (r.ranges) {
    (*j)["joint_limit_ticks"] = r.joint_limit_ticks;
    (*j)["min_joint_margin"] = jsonNumber(r.min_joint_margin);  // rad | m
  }
  if (!r.clearances.empty()) {
    json list = json::array();
    for (const RunResult::Clearance& x : r.clearances) {
      list.push_back({{"task", x.task}, {"min_distance_m", jsonNumber(x.min_distance)}, {"bound_m", x.bound}});
    }
    (*j)["clearances"] = list;  // vehicle_altitude, obstacle tasks: the smallest distance over the run
    (*j)["clearance_guard_ticks"] = r.clearance_guard_ticks;
  }
}

void putVehicle(const Config& c, const VehicleSummary& v, json* j) {
  if (!v.present) return;
  json veh;
  veh["type"] = toString(v.type);
  veh["body"] = c.vehicle.body;
  veh["locked"] = v.locked;
  const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  json pose;
  for (int a = 0; a < 6; ++a) pose[names[a]] = jsonNumber(v.final_pose[a]);
  veh["final_pose"] = pose;  // m, rad
  veh["distance_m"] = jsonNumber(v.distance);
  for (const auto& [name, value] : v.fields) veh[name] = jsonNumber(value);  // the vehicle kind's own
  if (!v.thruster_names.empty()) {
    json rows = json::array();
    for (Eigen::Index i = 0; i < v.allocation.rows(); ++i) {
      json row = json::array();
      for (Eigen::Index col = 0; col < v.allocation.cols(); ++col) row.push_back(jsonNumber(v.allocation(i, col)));
      rows.push_back(row);
    }
    veh["thrusters"] = v.thruster_names;
    veh["actuated_dofs"] = v.actuated_dofs;
    veh["allocation_matrix"] = rows;  // 6 x m: rows surge sway heave roll pitch yaw [N, N m per unit ctrl]
  }
  (*j)["vehicle"] = veh;
}

// Measured conditions a user must know (sim/run_health.h), always present (empty: none).
void putWarnings(const RunResult& r, json* j) {
  json w = json::array();
  for (const RunWarning& x : r.warnings) w.push_back({{"kind", x.kind}, {"message", x.message}});
  (*j)["warnings"] = w;
}

void putColumnsAndWorkspace(const RunResult& r, json* j) {
  json& cols = (*j)["columns"] = json::array();  // of log.csv, in file order
  for (const LogColumnInfo& col : r.log_columns) {
    json& entry = cols.emplace_back(json::object());  // built in place: an initializer list copies each value twice
    entry["name"] = col.name;
    entry["unit"] = col.unit;
    entry["meaning"] = col.meaning;
  }
  if (!r.workspace) return;
  const PlanarWorkspace& w = *r.workspace;
  (*j)["workspace"] = {{"center", {w.center.x(), w.center.y(), w.center.z()}},
                       {"inner_radius_m", w.inner_radius},
                       {"outer_radius_m", w.outer_radius}};
}

}  // namespace

std::string summaryJson(const Config& c, const RunResult& r) {
  json j;
  putProvenance(c, r, &j);
  putMetrics(c, r, &j);
  putModelUse(r.model, &j);
  putTasks(c, r, &j);
  putVehicle(c, r.vehicle, &j);
  putWarnings(r, &j);
  putColumnsAndWorkspace(r, &j);
  return j.dump(2) + "\n";
}

}  // namespace vmsim
