#include "sim/experiment.h"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/io/atomic_file.h"
#include "core/config/effective_config.h"
#include "core/io/number_format.h"
#include "core/control/rate_controller.h"
#include "core/config/run_size.h"
#include "core/version.h"
#include "sim/controller_setup.h"
#include "sim/model/mujoco_model.h"
#include "sim/model/model_cache.h"
#include "sim/log/run_log.h"
#include "sim/model/drive_plan.h"
#include "sim/model/kinematic_chain.h"

namespace vmsim {

const char* toString(RunStatus s) {
  switch (s) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Diverged: return "diverged";
    case RunStatus::Cancelled: return "cancelled";
  }
  return "unknown";
}

namespace {

TickRecord tickRecord(long k, double t, const TargetState& target, const Frame& ee, const RateCommand& cmd,
                      const Eigen::VectorXd& zeta, const mjData* d, RateController* controller) {
  TickRecord rec;
  rec.index = k;
  rec.t = t;
  rec.target = target;
  rec.ee = ee;
  rec.pos_err = cmd.pos_err;
  rec.ori_err = cmd.ori_err;
  rec.zeta = &zeta;
  rec.limit_scale = cmd.limit_scale;
  rec.status = cmd.status;
  rec.saturated = cmd.limit_scale < 1.0;
  rec.range_guard_acted = cmd.range_guard_acted;
  rec.data = d;
  rec.controller = controller;
  return rec;
}

// Whether the run stops after tick `rec`: Diverged or Cancelled with the reason, else Ok.
RunStatus stopCondition(const Config& config, const Plant& plant, const TickRecord& rec,
                        const std::atomic<bool>* cancel, std::string* reason) {
  // The reason's text is built only when the run stops (no allocation on a normal tick).
  auto at = [&rec] { return " at t = " + std::to_string(rec.t) + " s"; };
  if (!plant.stateIsFinite() || !std::isfinite(rec.pos_err) || !rec.zeta->allFinite()) {
    *reason = "the simulation state became non-finite" + at();
    return RunStatus::Diverged;
  }
  if (rec.pos_err > config.sim.divergence_error) {
    *reason = "position error " + std::to_string(rec.pos_err) + " m exceeded sim.divergence_error = " +
              std::to_string(config.sim.divergence_error) + " m" + at();
    return RunStatus::Diverged;
  }
  if (cancel && cancel->load()) {
    *reason = "cancelled" + at();
    return RunStatus::Cancelled;
  }
  return RunStatus::Ok;
}

std::string actuatorName(const mjModel* m, int a) {
  const char* n = mj_id2name(m, mjOBJ_ACTUATOR, a);
  return n && *n ? n : "actuator" + std::to_string(a);
}

// The model facts of the run, for the report and summary.json.
ModelUse describeModelUse(const Plant& plant, const Config& config, const DrivePlan* plan) {
  const mjModel* m = plant.model();
  ModelUse u;
  u.end_effector = plant.endEffectorSpec().describe();
  for (int j : plant.uncontrolledJoints()) u.uncontrolled.push_back(jointName(m, j));
  u.keyframe = plant.initialKeyframe().name;
  u.keyframe_source = plant.initialKeyframe().source;
  u.dynamic = config.sim.mode == SimMode::Dynamic;
  if (!plan) return u;
  u.drive_requested = toString(plan->requested);
  u.drive_used = plan->used();
  for (size_t i = 0; i < plan->joint_actuator.size(); ++i) {
    if (plan->joint_actuator[i] < 0) continue;
    u.drive_actuators.push_back(plant.armJointNames()[i] + ": " + actuatorName(m, plan->joint_actuator[i]) + " (" +
                                toString(plan->joint_kind[i]) + ")");
  }
  for (int a : plan->disabled) u.switched_off.push_back(actuatorName(m, a));
  for (int a : plan->held) u.held.push_back(actuatorName(m, a));
  return u;
}

}  // namespace

std::string effectiveConfigHeaderAndYaml(const Config& config) {
  std::string header = "The effective config of a vmsim run: every key with the value the run used (defaults\n"
                       "filled, paths absolute). `vmsim run config.effective.yaml` repeats the run (same log.csv).\n"
                       "vmsim " + std::string(buildVersion()) + ", MuJoCo " + mujocoVersion() + "\n"
                       "from: " + config.source + "\n";
  for (const std::string& o : config.overrides) header += "--set " + o + "\n";
  return effectiveConfigYaml(config, header);
}

RunResult runExperiment(const Config& config, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::shared_ptr<const LoadedModel> compiled = options.models ? options.models->get(config) : nullptr;
  Plant plant(config, compiled.get());
  plant.recordStepInputs(options.step_inputs);
  const Target target(config.target);
  RateController controller = makeRateController(config, plant);
  if (const DrivePlan* plan = plant.drivePlan()) {
    for (const std::string& w : plan->warnings) std::fprintf(stderr, "vmsim: warning: %s\n", w.c_str());
  }
  const int log_columns = logColumnCount(plant, &controller);
  const bool writes_log = !options.out_dir.empty() && options.write_log;
  checkRunSize(config, writes_log ? log_columns : 0, options.allow_large);  // before any work
  const double dt_control = config.sim.timestep * config.sim.control_every;
  const long ticks = controlTicks(config.sim);  // throws ConfigError where the count would overflow

  // Observers: log.csv first, then the caller's (renderer, progress, recorders).
  std::optional<RunLogWriter> log;
  std::vector<RunObserver*> observers;
  if (!options.out_dir.empty()) {
    ensureDirectory(options.out_dir);
    if (options.write_summary) {
      writeFileAtomically((std::filesystem::path(options.out_dir) / "config.effective.yaml").string(),
                          effectiveConfigHeaderAndYaml(config));
    }
  }
  if (writes_log) {
    observers.push_back(
        &log.emplace((std::filesystem::path(options.out_dir) / "log.csv").string(), config.log_every, &controller));
  }
  observers.insert(observers.end(), options.observers.begin(), options.observers.end());

  RunResult result;
  result.dof_names = plant.dofNames();
  result.model = describeModelUse(plant, config, plant.drivePlan());
  result.log_column_count = log_columns;
  result.log_columns = logColumnTable(runLogColumns(plant, &controller));
  plant.refreshKinematics();
  result.workspace = planarWorkspace(plant);
  TrackingMetrics metrics(config.settle_threshold);
  Matrix6Xd J(6, plant.nzeta());
  Eigen::VectorXd zeta(plant.nzeta());
  Eigen::VectorXd q_arm(plant.armDof());
  // per-task error norms and the range guarantee
  const std::vector<Task*>& tasks = controller.tasks();
  const Eigen::Index ntasks = static_cast<Eigen::Index>(tasks.size());
  Eigen::VectorXd task_sq = Eigen::VectorXd::Zero(ntasks), task_err = Eigen::VectorXd::Zero(ntasks);
  const JointRanges& ranges = controller.ranges();
  result.ranges = controller.guaranteeOn();
  result.min_joint_margin = std::numeric_limits<double>::infinity();
  for (RunObserver* o : observers) o->onStart(plant, config);

  plant.data()->time = 0.0;
  for (long k = 0; k <= ticks; ++k) {
    const double t = static_cast<double>(k) * dt_control;
    // target -> plant state -> controller -> observers -> plant.step
    const TargetState ts = target.at(t);
    plant.beginTick(ts);
    plant.jacobian(&J);
    const TaskInputs in = controllerInputs(plant, J, ts, &q_arm);
    const RateCommand& cmd = controller.tick(in, dt_control);
    zeta = cmd.zeta;
    TickRecord rec = tickRecord(k, t, ts, in.ee, cmd, zeta, plant.data(), &controller);
    rec.joint_margin = ranges.margin(q_arm);
    // the run's smallest sigma_min: log.csv's writer takes the logged ticks'; of the others
    // only a tick that may lower it computes its measures
    const double sigma_min = (log && log->derivesSigmaMin(k)) || controller.sigmaMinCertainlyAtLeast(metrics.minSigmaMin())
                                 ? std::numeric_limits<double>::infinity()
                                 : controller.measures().sigma_min;
    metrics.add(t, rec.pos_err, rec.ori_err, zeta.cwiseAbs().maxCoeff(), sigma_min, rec.saturated,
                rec.status != SolveStatus::Ok);
    for (Eigen::Index i = 0; i < ntasks; ++i) {
      task_err[i] = tasks[static_cast<size_t>(i)]->errorNorm();
      task_sq[i] += task_err[i] * task_err[i];
    }
    if (result.ranges) {
      result.min_joint_margin = std::min(result.min_joint_margin, rec.joint_margin);
      result.joint_limit_ticks += cmd.range_guard_acted ? 1 : 0;
    }
    for (RunObserver* o : observers) o->onTick(plant, rec);
    result.sim_time = t;

    result.status = stopCondition(config, plant, rec, options.cancel, &result.reason);
    if (result.status != RunStatus::Ok || k == ticks) break;

    const StepReport step = plant.step(zeta, dt_control);
    result.physics_steps += step.physics_steps;
    if (step.unstable) {
      // MuJoCo has reset the state to qpos0: what follows would be a different experiment.
      result.status = RunStatus::Diverged;
      result.reason = "MuJoCo reported an unstable simulation (NaN, Inf or huge value in qpos/qvel/qacc) at t = " +
                      std::to_string(step.unstable_time) + " s and reset the state; try a smaller sim.timestep (now " +
                      formatNumber(config.sim.timestep) + " s) or lower gains";
      break;
    }
  }
  if (log) metrics.lowerSigmaMin(log->drainMinSigmaMin());
  result.metrics = metrics.summary();
  if (tasks.size() > 1) {
    const double n = static_cast<double>(std::max(1L, result.metrics.ticks));
    for (Eigen::Index i = 0; i < ntasks; ++i) {
      result.tasks.push_back({tasks[static_cast<size_t>(i)]->name(), std::sqrt(task_sq[i] / n), task_err[i]});
    }
  }
  if (const Vehicle* vehicle = plant.vehicle()) result.vehicle = vehicle->summary(plant.data(), plant.vehicleLocked());
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  for (RunObserver* o : observers) o->onFinish(plant, result);
  if (!options.out_dir.empty() && options.write_summary) {
    writeFileAtomically((std::filesystem::path(options.out_dir) / "summary.json").string(), summaryJson(config, result));
  }
  return result;
}

std::string summaryJson(const Config& c, const RunResult& r) {
  using json = nlohmann::ordered_json;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  const TrackingSummary& m = r.metrics;
  json j;
  j["status"] = toString(r.status);
  j["reason"] = r.reason;
  j["config"] = c.source;
  j["overrides"] = c.overrides;
  j["effective_config"] = "config.effective.yaml";
  j["vmsim_version"] = buildVersion();
  j["mujoco_version"] = mujocoVersion();
  j["mode"] = toString(c.sim.mode);
  j["task"] = toString(c.task);
  j["method"] = toString(c.controller.method);
  j["gain"] = c.controller.gain;
  j["feedforward"] = c.controller.feedforward;
  j["open_loop"] = c.controller.open_loop;
  j["dofs"] = r.dof_names;
  j["rms_position_error_m"] = num(m.rms_position_error);
  j["max_position_error_m"] = num(m.max_position_error);
  j["final_position_error_m"] = num(m.final_position_error);
  j["rms_orientation_error_rad"] = num(m.rms_orientation_error);
  j["settle_time_s"] = num(m.settle_time);
  j["settle_threshold_m"] = c.settle_threshold;
  j["peak_speed"] = num(m.peak_speed);
  j["min_sigma_min"] = num(m.min_sigma_min);
  j["saturated_ticks"] = m.saturated_ticks;
  j["degraded_ticks"] = m.degraded_ticks;
  j["control_ticks"] = m.ticks;
  j["physics_steps"] = r.physics_steps;
  j["sim_time_s"] = r.sim_time;
  j["wall_time_s"] = r.wall_time;
  const ModelUse& u = r.model;
  if (u.end_effector.rfind("site", 0) != 0) j["end_effector"] = u.end_effector;
  if (!u.uncontrolled.empty()) j["uncontrolled_joints"] = u.uncontrolled;
  if (!u.keyframe.empty()) j["initial_state"] = {{"keyframe", u.keyframe}, {"source", u.keyframe_source}};
  if (u.dynamic) {
    json drive;
    drive["requested"] = u.drive_requested;
    drive["used"] = u.drive_used;
    if (!u.drive_actuators.empty()) drive["actuators"] = u.drive_actuators;
    if (!u.switched_off.empty()) drive["switched_off"] = u.switched_off;
    if (!u.held.empty()) drive["held_at_initial_ctrl"] = u.held;
    j["drive"] = drive;
  }
  if (!r.tasks.empty()) {
    j["priority"] = toString(c.controller.priority);
    json tasks = json::array();
    for (const TaskErrorSummary& t : r.tasks) {
      json e;
      e["name"] = t.name;
      e["rms_error"] = num(t.rms_error);
      e["final_error"] = num(t.final_error);
      tasks.push_back(e);
    }
    j["tasks"] = tasks;  // priority order; error norms in each task's units (docs/task_priority.md)
  }
  if (r.ranges) {
    j["joint_limit_ticks"] = r.joint_limit_ticks;
    j["min_joint_margin"] = num(r.min_joint_margin);  // rad | m
  }
  if (r.vehicle.present) {
    const VehicleSummary& v = r.vehicle;
    json veh;
    veh["type"] = toString(v.type);
    veh["body"] = c.vehicle.body;
    veh["locked"] = v.locked;
    const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
    json pose;
    for (int a = 0; a < 6; ++a) pose[names[a]] = num(v.final_pose[a]);
    veh["final_pose"] = pose;  // m, rad
    veh["distance_m"] = num(v.distance);
    for (const auto& [name, value] : v.fields) veh[name] = num(value);  // the vehicle kind's own
    j["vehicle"] = veh;
  }
  json cols = json::array();
  for (const LogColumnInfo& col : r.log_columns) cols.push_back({{"name", col.name}, {"unit", col.unit}, {"meaning", col.meaning}});
  j["columns"] = cols;  // of log.csv, in file order
  if (r.workspace) {
    const PlanarWorkspace& w = *r.workspace;
    j["workspace"] = {{"center", {w.center.x(), w.center.y(), w.center.z()}},
                      {"inner_radius_m", w.inner_radius},
                      {"outer_radius_m", w.outer_radius}};
  }
  return j.dump(2) + "\n";
}

}  // namespace vmsim
