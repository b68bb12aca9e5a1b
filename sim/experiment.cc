#include "sim/experiment.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include "core/config/effective_config.h"
#include "core/config/run_size.h"
#include "core/control/rate_controller.h"
#include "core/io/atomic_file.h"
#include "core/io/number_format.h"
#include "core/tasks/sensed_distance_task.h"
#include "core/version.h"
#include "sim/clearance_guard.h"
#include "sim/controller_setup.h"
#include "sim/distance_sensors.h"
#include "sim/log/run_log.h"
#include "sim/log/run_summary.h"
#include "sim/model/drive_plan.h"
#include "sim/model/kinematic_chain.h"
#include "sim/model/model_cache.h"
#include "sim/model/mujoco_model.h"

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
    *reason = "position error " + std::to_string(rec.pos_err) +
              " m exceeded sim.divergence_error = " + std::to_string(config.sim.divergence_error) + " m" + at();
    return RunStatus::Diverged;
  }
  if (cancel && cancel->load()) {
    *reason = "cancelled" + at();
    return RunStatus::Cancelled;
  }
  return RunStatus::Ok;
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
  std::string header =
      "The effective config of a vmsim run: every key with the value the run used (defaults\n"
      "filled, paths absolute). `vmsim run config.effective.yaml` repeats the run (same log.csv).\n"
      "vmsim " +
      std::string(buildVersion()) + ", MuJoCo " + mujocoVersion() +
      "\n"
      "from: " +
      config.source + "\n";
  for (const std::string& o : config.overrides) header += "--set " + o + "\n";
  return effectiveConfigYaml(config, header);
}

namespace {

// What the loop accumulates besides TrackingMetrics: each task's error norm (rms, final) and
// the range guarantee's statistics.
class StackStatistics {
 public:
  StackStatistics(const RateController& controller, RunResult* result)
      : tasks_(controller.tasks()),
        sq_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tasks_.size()))),
        last_(sq_),
        result_(result) {
    result_->ranges = controller.guaranteeOn();
    result_->min_joint_margin = std::numeric_limits<double>::infinity();
    for (const Task* t : tasks_) {
      if (const auto* s = dynamic_cast<const SensedDistanceTask*>(t)) {
        sensed_.push_back(s);
        result_->clearances.push_back({t->name(), std::numeric_limits<double>::infinity(), s->bound(0)});
      }
    }
  }
  void add(const TickRecord& rec) {
    for (Eigen::Index i = 0; i < sq_.size(); ++i) {
      last_[i] = tasks_[static_cast<size_t>(i)]->errorNorm();
      sq_[i] += last_[i] * last_[i];
    }
    for (size_t i = 0; i < sensed_.size(); ++i) {
      double& m = result_->clearances[i].min_distance;
      m = std::min(m, sensed_[i]->smallestValue());
    }
    result_->clearance_guard_ticks += rec.clearance_guard_acted ? 1 : 0;
    if (!result_->ranges) return;
    result_->min_joint_margin = std::min(result_->min_joint_margin, rec.joint_margin);
    result_->joint_limit_ticks += rec.range_guard_acted ? 1 : 0;
  }
  // The per-task summary, for a stack of more than one task.
  void finish(long ticks) const {
    if (tasks_.size() < 2) return;
    const double n = static_cast<double>(std::max(1L, ticks));
    for (Eigen::Index i = 0; i < sq_.size(); ++i) {
      result_->tasks.push_back({tasks_[static_cast<size_t>(i)]->name(), std::sqrt(sq_[i] / n), last_[i]});
    }
  }

 private:
  const std::vector<Task*>& tasks_;
  std::vector<const SensedDistanceTask*> sensed_;
  Eigen::VectorXd sq_, last_;
  RunResult* result_;
};

// What the model reading and the drive plan noted (rewrites of newer MJCF, actuators held).
std::vector<RunWarning> modelWarnings(const Plant& plant) {
  std::vector<RunWarning> out;
  for (const std::string& w : plant.modelWarnings()) out.push_back({"model_rewrite", w});
  if (const DrivePlan* plan = plant.drivePlan()) {
    for (const std::string& w : plan->warnings) out.push_back({"drive", w});
  }
  return out;
}

// The run's outputs directory and its observers: log.csv's writer first (always there: it
// also computes every tick's singular-value measures; without a log it writes no file), then
// the caller's (renderer, progress, recorders).
std::vector<RunObserver*> attachObservers(const Config& config, const RunOptions& options,
                                          const RateController& controller, std::optional<RunLogWriter>* log) {
  const bool writes_log = !options.out_dir.empty() && options.write_log;
  if (!options.out_dir.empty()) {
    ensureDirectory(options.out_dir);
    if (options.write_summary) {
      writeFileAtomically((std::filesystem::path(options.out_dir) / "config.effective.yaml").string(),
                          effectiveConfigHeaderAndYaml(config));
    }
  }
  const std::string path = writes_log ? (std::filesystem::path(options.out_dir) / "log.csv").string() : "";
  std::vector<RunObserver*> observers{&log->emplace(path, config.log_every, &controller)};
  observers.insert(observers.end(), options.observers.begin(), options.observers.end());
  return observers;
}

// The vehicle_altitude and obstacle tasks' sensors and their hard guarantee (none without such
// tasks). Dynamic mode: the guarantee looks over the low-level loops' lag (5 / low_level.kv
// for the arm, 2 / vehicle.kv for a floating base) and keeps 2 mm clear above each bound.
struct ClearanceTasks {
  DistanceSensors sensors;
  ClearanceGuard guard;
  ClearanceTasks(const Config& c, const Plant& p)
      : sensors(c, p), guard(p, sensors, brakingTime(c, p), c.sim.mode == SimMode::Dynamic ? 2e-3 : 0.0) {}
  static double brakingTime(const Config& c, const Plant& p) {
    if (c.sim.mode != SimMode::Dynamic) return 0.0;
    const double arm = 5.0 / c.low_level.kv;
    return p.vehicle() && p.vehicle()->turnsFreely() ? std::max(arm, 2.0 / c.vehicle.kv) : arm;
  }
  // Measures the sensors into the controller's inputs.
  void sense(Plant* plant, TaskInputs* in) {
    if (sensors.empty()) return;
    sensors.measure(plant, plant->data());
    in->sensed = &sensors.readings();
  }
};

// The loop over control ticks k = 0..ticks: target -> plant state -> controller -> observers
// -> stop conditions -> plant.step. Fills the result's status, reason, time and step counts.
void runTicks(const Config& config, const RunOptions& options, Plant* plant, RateController* controller,
              const std::vector<RunObserver*>& observers, TrackingMetrics* metrics, RunHealth* health,
              RunResult* result) {
  const Target target(config.target);
  const double dt_control = config.sim.timestep * config.sim.control_every;
  const long ticks = controlTicks(config.sim);
  Matrix6Xd J(6, plant->nzeta());
  Eigen::VectorXd zeta(plant->nzeta());
  Eigen::VectorXd q_arm(plant->armDof());
  StackStatistics stack(*controller, result);
  ClearanceTasks clearance(config, *plant);
  const JointRanges& ranges = controller->ranges();
  plant->data()->time = 0.0;
  for (long k = 0; k <= ticks; ++k) {
    const double t = static_cast<double>(k) * dt_control;
    const TargetState ts = target.at(t);
    plant->beginTick(ts);
    health->sampleTick(*plant, t, k > 0 ? &zeta : nullptr);  // zeta: the command held over the last period
    plant->jacobian(&J);
    TaskInputs in = controllerInputs(*plant, J, ts, &q_arm);
    clearance.sense(plant, &in);
    const RateCommand& cmd = controller->tick(in, dt_control);
    zeta = cmd.zeta;
    const bool clearance_acted = clearance.guard.apply(plant, clearance.sensors, dt_control, &zeta);
    TickRecord rec = tickRecord(k, t, ts, in.ee, cmd, zeta, plant->data(), controller);
    rec.clearance_guard_acted = clearance_acted;
    rec.joint_margin = ranges.margin(q_arm);
    metrics->add(t, rec.pos_err, rec.ori_err, zeta.cwiseAbs().maxCoeff(), rec.saturated, rec.status != SolveStatus::Ok);
    stack.add(rec);
    for (RunObserver* o : observers) o->onTick(*plant, rec);
    result->sim_time = t;
    result->status = stopCondition(config, *plant, rec, options.cancel, &result->reason);
    if (result->status != RunStatus::Ok || k == ticks) break;
    const StepReport step = plant->step(zeta, dt_control);
    result->physics_steps += step.physics_steps;
    if (step.unstable) {
      // MuJoCo has reset the state to qpos0: what follows would be a different experiment.
      result->status = RunStatus::Diverged;
      result->reason = "MuJoCo reported an unstable simulation (NaN, Inf or huge value in qpos/qvel/qacc) at t = " +
                       std::to_string(step.unstable_time) + " s and reset the state; try a smaller sim.timestep (now " +
                       formatNumber(config.sim.timestep) + " s) or lower gains";
      break;
    }
  }
  stack.finish(metrics->summary().ticks);
}

}  // namespace

RunResult runExperiment(const Config& config, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::shared_ptr<const LoadedModel> compiled = options.models ? options.models->get(config) : nullptr;
  Plant plant(config, compiled.get());
  plant.recordStepInputs(options.step_inputs);
  RateController controller = makeRateController(config, plant);
  const int log_columns = logColumnCount(plant, &controller);
  const bool writes_log = !options.out_dir.empty() && options.write_log;
  checkRunSize(config, writes_log ? log_columns : 0, options.allow_large);  // before any work
  (void)controlTicks(config.sim);  // throws ConfigError where the count would overflow

  std::optional<RunLogWriter> log;
  const std::vector<RunObserver*> observers = attachObservers(config, options, controller, &log);
  RunResult result;
  result.dof_names = plant.dofNames();
  result.model = describeModelUse(plant, config, plant.drivePlan());
  result.log_column_count = log_columns;
  result.log_columns = logColumnTable(runLogColumns(plant, &controller));
  plant.refreshKinematics();
  result.workspace = planarWorkspace(plant);
  for (RunObserver* o : observers) o->onStart(plant, config);

  TrackingMetrics metrics(config.settle_threshold);
  RunHealth health(plant, config);
  runTicks(config, options, &plant, &controller, observers, &metrics, &health, &result);
  metrics.lowerSigmaMin(log->drainMinSigmaMin());
  result.metrics = metrics.summary();
  result.warnings = modelWarnings(plant);
  if (result.status == RunStatus::Ok) {
    for (RunWarning& w : health.warnings(plant, result.metrics)) result.warnings.push_back(std::move(w));
  }
  if (const Vehicle* vehicle = plant.vehicle()) result.vehicle = vehicle->summary(plant.data(), plant.vehicleLocked());
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  for (RunObserver* o : observers) o->onFinish(plant, result);
  if (!options.out_dir.empty() && options.write_summary) {
    writeFileAtomically((std::filesystem::path(options.out_dir) / "summary.json").string(),
                        summaryJson(config, result));
  }
  return result;
}

}  // namespace vmsim
