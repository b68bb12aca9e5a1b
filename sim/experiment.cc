#include "sim/experiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/effective_config.h"
#include "core/number_format.h"
#include "core/version.h"
#include "core/rate_controller.h"
#include "sim/controller_setup.h"
#include "sim/atomic_file.h"
#include "sim/csv_log_writer.h"
#include "sim/joint_velocity_controller.h"
#include "sim/log_columns.h"
#include "sim/mujoco_model.h"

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

// MuJoCo's instability warnings (mj_checkPos/Vel/Acc reset mjData when they fire).
bool mujocoReportedInstability(const mjData* d) {
  return d->warning[mjWARN_BADQPOS].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
         d->warning[mjWARN_BADQACC].number > 0;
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
  Plant plant(config);
  const Target target(config.target);
  RateController controller = makeRateController(config, plant);
  JointVelocityController low_level(config.low_level, plant);

  const double dt_control = config.sim.timestep * config.sim.control_every;
  const long ticks = controlTicks(config.sim);  // throws ConfigError where the count would overflow

  std::unique_ptr<CsvLogWriter> log;
  std::vector<double> row;
  if (!options.out_dir.empty()) {
    ensureDirectory(options.out_dir);
    if (options.write_summary) {
      writeFileAtomically((std::filesystem::path(options.out_dir) / "config.effective.yaml").string(),
                          effectiveConfigHeaderAndYaml(config));
    }
  }
  const LogRow log_row(plant, config);
  if (!options.out_dir.empty() && options.write_log) {
    log = std::make_unique<CsvLogWriter>((std::filesystem::path(options.out_dir) / "log.csv").string(), log_row.names());
    row.resize(log_row.columns().size());
  }

  RunResult result;
  result.dof_names = plant.dofNames();
  result.log_columns = log_row.columns();
  plant.refreshKinematics();
  result.workspace = planarWorkspace(plant);
  TrackingMetrics metrics(config.settle_threshold);
  Matrix6Xd J(6, plant.nzeta());
  Eigen::VectorXd zeta(plant.nzeta());
  // Vehicle bookkeeping, sized once.
  Vehicle* vehicle = plant.vehicle();
  const int nnu = plant.nnu();
  Eigen::VectorXd arm_cmd(plant.armDof());
  Eigen::VectorXd nu_cmd = Eigen::VectorXd::Zero(nnu);
  Eigen::VectorXd nu_meas = Eigen::VectorXd::Zero(vehicle ? vehicle->nnu() : 0);
  Vector6d eta = Vector6d::Zero();
  Eigen::Vector3d last_ref = vehicle ? vehicle->referencePoint(plant.data()) : Eigen::Vector3d::Zero();
  double distance = 0, peak_slip = 0;
  for (RunObserver* o : options.observers) o->onStart(plant, config);

  mjData* d = plant.data();
  d->time = 0.0;
  for (long k = 0; k <= ticks; ++k) {
    const double t = static_cast<double>(k) * dt_control;
    // 1. target and state at t_k
    const TargetState ts = target.at(t);
    plant.showTarget(ts);
    plant.refreshKinematics();
    const Frame ee = plant.endEffector();
    plant.jacobian(&J);
    // 2. the resolved-rate command
    const RateCommand& cmd = controller.tick(J, ee, ts);
    zeta = cmd.zeta;
    const bool saturated = cmd.limit_scale < 1.0;
    const bool degraded = cmd.status != SolveStatus::Ok;
    metrics.add(t, cmd.pos_err, cmd.ori_err, zeta.cwiseAbs().maxCoeff(), cmd.measures.sigma_min, saturated, degraded);
    double slip = 0;
    if (vehicle) {
      eta = vehicle->pose(d);
      vehicle->measuredNu(d, nu_meas);
      slip = vehicle->lateralSlip(d);
      peak_slip = std::max(peak_slip, std::abs(slip));
      const Eigen::Vector3d ref = vehicle->referencePoint(d);
      distance += (ref - last_ref).norm();
      last_ref = ref;
    }
    // 3. log and observers
    if (log && k % config.log_every == 0) {
      log_row.fill(plant, t, ts, ee, cmd, zeta, nu_meas, slip, row.data());
      log->writeRow(row.data(), row.size());
    }
    TickRecord rec;
    rec.t = t;
    rec.target = ts;
    rec.ee = ee;
    rec.pos_err = cmd.pos_err;
    rec.ori_err = cmd.ori_err;
    rec.zeta = &zeta;
    rec.sigma_min = cmd.measures.sigma_min;
    rec.manipulability = cmd.measures.manipulability;
    rec.condition = cmd.measures.condition;
    rec.status = cmd.status;
    rec.saturated = saturated;
    for (RunObserver* o : options.observers) o->onTick(plant, rec);
    result.sim_time = t;

    // 4. stop conditions
    if (!plant.stateIsFinite() || !std::isfinite(cmd.pos_err) || !zeta.allFinite()) {
      result.status = RunStatus::Diverged;
      result.reason = "the simulation state became non-finite at t = " + std::to_string(t) + " s";
      break;
    }
    if (cmd.pos_err > config.sim.divergence_error) {
      result.status = RunStatus::Diverged;
      result.reason = "position error " + std::to_string(cmd.pos_err) + " m exceeded sim.divergence_error = " +
                      std::to_string(config.sim.divergence_error) + " m at t = " + std::to_string(t) + " s";
      break;
    }
    if (options.cancel && options.cancel->load()) {
      result.status = RunStatus::Cancelled;
      result.reason = "cancelled at t = " + std::to_string(t) + " s";
      break;
    }
    if (k == ticks) break;

    // 5. apply the command over one control period
    if (config.sim.mode == SimMode::Kinematic) {
      plant.integrateKinematic(zeta, dt_control);
    } else {
      arm_cmd = zeta.tail(plant.armDof());
      nu_cmd = zeta.head(nnu);
      double step_time = d->time;  // MuJoCo resets d->time with the state when it is unstable
      bool unstable = false;
      for (int s = 0; s < config.sim.control_every && !unstable; ++s) {
        step_time = d->time;
        mj_step1(plant.model(), d);
        low_level.apply(&plant, arm_cmd, config.sim.timestep);
        if (nnu > 0) vehicle->applyDynamic(plant.model(), d, nu_cmd, config.sim.timestep);
        mj_step2(plant.model(), d);
        plant.holdVehicle();  // locked: pin the free joint (no-op otherwise)
        if (vehicle) peak_slip = std::max(peak_slip, std::abs(vehicle->lateralSlip(d)));
        ++result.physics_steps;
        unstable = mujocoReportedInstability(d);
      }
      if (unstable) {
        // MuJoCo has reset the state to qpos0: what follows would be a different experiment.
        result.status = RunStatus::Diverged;
        result.reason = "MuJoCo reported an unstable simulation (NaN, Inf or huge value in qpos/qvel/qacc) at t = " +
                        std::to_string(step_time) + " s and reset the state; try a smaller sim.timestep (now " +
                        formatNumber(config.sim.timestep) + " s) or lower gains";
        break;
      }
    }
  }
  if (log) log->close();
  result.metrics = metrics.summary();
  if (vehicle) {
    VehicleSummary& vs = result.vehicle;
    vs.present = true;
    vs.type = toString(vehicle->type());
    vs.locked = plant.vehicleLocked();
    vs.final_pose = vehicle->pose(d);
    vs.distance = distance;
    vs.peak_lateral_slip = peak_slip;
  }
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  for (RunObserver* o : options.observers) o->onFinish(plant, result);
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
  j["method"] = c.controller.method;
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
  if (r.vehicle.present) {
    const VehicleSummary& v = r.vehicle;
    json veh;
    veh["type"] = v.type;
    veh["body"] = c.vehicle.body;
    veh["locked"] = v.locked;
    const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
    json pose;
    for (int a = 0; a < 6; ++a) pose[names[a]] = num(v.final_pose[a]);
    veh["final_pose"] = pose;  // m, rad
    veh["distance_m"] = num(v.distance);
    if (v.type == "wheeled") veh["peak_lateral_slip_mps"] = num(v.peak_lateral_slip);
    j["vehicle"] = veh;
  }
  json cols = json::array();
  for (const LogColumn& col : r.log_columns) cols.push_back({{"name", col.name}, {"unit", col.unit}, {"meaning", col.meaning}});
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
