#include "sim/experiment.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>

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

// The loop's parts, in a named namespace: Experiment::Run holds them as members.
namespace experiment_parts {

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

}  // namespace experiment_parts

using namespace experiment_parts;

struct Experiment::Run {
  Run(const Config& c, const RunOptions& o)
      : config(c),
        options(o),
        wall_start(std::chrono::steady_clock::now()),
        compiled(options.models ? options.models->get(config) : nullptr),
        plant(config, compiled.get(), options.models),
        controller(makeRateController(config, plant)) {
    plant.recordStepInputs(options.step_inputs);
  }
  Config config;
  RunOptions options;
  std::chrono::steady_clock::time_point wall_start;
  std::shared_ptr<const LoadedModel> compiled;
  Plant plant;
  RateController controller;
  std::optional<RunLogWriter> log;
  std::vector<RunObserver*> observers;
  RunResult result;
  // Built after the observers' onStart, in the order the loop has always built them.
  std::optional<TrackingMetrics> metrics;
  std::optional<RunHealth> health;
  std::optional<Target> target;
  std::optional<StackStatistics> stack;
  std::optional<ClearanceTasks> clearance;
  double dt_control = 0;
  long ticks = 0;
  Matrix6Xd J;
  Eigen::VectorXd zeta, q_arm, builtin;  // zeta: the command held over the last period
  // The prepared tick k.
  long k = 0;
  double t = 0;
  TargetState ts;
  TaskInputs in;
  const RateCommand* cmd = nullptr;
  bool clearance_acted = false;
  bool done = false, finished = false;
};

Experiment::Experiment(const Config& config, const RunOptions& options) : run_(std::make_unique<Run>(config, options)) {
  Run& r = *run_;
  const int log_columns = logColumnCount(r.plant, &r.controller);
  const bool writes_log = !r.options.out_dir.empty() && r.options.write_log;
  checkRunSize(r.config, writes_log ? log_columns : 0, r.options.allow_large);  // before any work
  r.ticks = controlTicks(r.config.sim);  // throws ConfigError where the count would overflow
  r.observers = attachObservers(r.config, r.options, r.controller, &r.log);
  r.result.dof_names = r.plant.dofNames();
  r.result.model = describeModelUse(r.plant, r.config, r.plant.drivePlan());
  r.result.log_column_count = log_columns;
  r.result.log_columns = logColumnTable(runLogColumns(r.plant, &r.controller));
  r.plant.refreshKinematics();
  r.result.workspace = planarWorkspace(r.plant);
  r.clearance.emplace(r.config, r.plant);  // set-up (a scratch mjData): before the loop's start
  for (RunObserver* o : r.observers) o->onStart(r.plant, r.config);
  r.metrics.emplace(r.config.settle_threshold);
  r.health.emplace(r.plant, r.config);
  r.target.emplace(r.config.target);
  r.dt_control = r.config.sim.timestep * r.config.sim.control_every;
  r.J.resize(6, r.plant.nzeta());
  r.zeta = Eigen::VectorXd::Zero(r.plant.nzeta());
  r.builtin = r.zeta;
  r.q_arm.resize(r.plant.armDof());
  r.stack.emplace(r.controller, &r.result);
  r.plant.data()->time = 0.0;
  prepareTick();
}

Experiment::~Experiment() = default;

bool Experiment::done() const { return run_->done; }
long Experiment::tickIndex() const { return run_->k; }
double Experiment::time() const { return run_->t; }
const Plant& Experiment::plant() const { return run_->plant; }
const RateController& Experiment::controller() const { return run_->controller; }
const TargetState& Experiment::target() const { return run_->ts; }
const Eigen::VectorXd& Experiment::armPositions() const { return run_->q_arm; }
const RateCommand& Experiment::command() const { return *run_->cmd; }
const Eigen::VectorXd& Experiment::builtinZeta() const { return run_->builtin; }
const Eigen::VectorXd& Experiment::lastZeta() const { return run_->zeta; }
double Experiment::controlPeriod() const { return run_->dt_control; }

// Tick k up to its command: target -> plant state -> controller -> the clearance guarantee.
void Experiment::prepareTick() {
  Run& r = *run_;
  r.t = static_cast<double>(r.k) * r.dt_control;
  r.ts = r.target->at(r.t);
  r.plant.beginTick(r.ts);
  r.health->sampleTick(r.plant, r.t, r.k > 0 ? &r.zeta : nullptr);  // zeta: the command held over the last period
  r.plant.jacobian(&r.J);
  r.in = controllerInputs(r.plant, r.J, r.ts, &r.q_arm);
  r.clearance->sense(&r.plant, &r.in);
  r.cmd = &r.controller.tick(r.in, r.dt_control);
  r.builtin = r.cmd->zeta;
  r.clearance_acted = r.clearance->guard.apply(&r.plant, r.clearance->sensors, r.dt_control, &r.builtin);
}

void Experiment::advance() {
  if (run_->done) throw std::logic_error("Experiment::advance: the run is done");
  run_->zeta = run_->builtin;
  endTick(true);
}

void Experiment::advance(const Eigen::VectorXd& zeta) {
  if (run_->done) throw std::logic_error("Experiment::advance: the run is done");
  if (zeta.size() != run_->zeta.size()) {
    throw std::invalid_argument("the command zeta has " + std::to_string(zeta.size()) + " entries; the plant has " +
                                std::to_string(run_->zeta.size()) + " DOFs");
  }
  run_->zeta = zeta;
  endTick(false);
}

// The rest of tick k with the command in run_->zeta: observers -> stop conditions ->
// plant.step; then tick k + 1 is prepared. Fills the result's status, reason, time and steps.
void Experiment::endTick(bool builtin) {
  Run& r = *run_;
  TickRecord rec = tickRecord(r.k, r.t, r.ts, r.in.ee, *r.cmd, r.zeta, r.plant.data(), &r.controller);
  if (builtin) {
    rec.clearance_guard_acted = r.clearance_acted;
  } else {  // the caller's command, applied as given
    rec.limit_scale = 1;
    rec.saturated = false;
    rec.range_guard_acted = false;
  }
  rec.joint_margin = r.controller.ranges().margin(r.q_arm);
  r.metrics->add(r.t, rec.pos_err, rec.ori_err, r.zeta.cwiseAbs().maxCoeff(), rec.saturated,
                 rec.status != SolveStatus::Ok);
  r.stack->add(rec);
  for (RunObserver* o : r.observers) o->onTick(r.plant, rec);
  r.result.sim_time = r.t;
  r.result.status = stopCondition(r.config, r.plant, rec, r.options.cancel, &r.result.reason);
  r.done = r.result.status != RunStatus::Ok || r.k == r.ticks;
  if (r.done) return;
  const StepReport step = r.plant.step(r.zeta, r.dt_control);
  r.result.physics_steps += step.physics_steps;
  if (step.unstable) {
    // MuJoCo has reset the state to qpos0: what follows would be a different experiment.
    r.result.status = RunStatus::Diverged;
    r.result.reason = "MuJoCo reported an unstable simulation (NaN, Inf or huge value in qpos/qvel/qacc) at t = " +
                      std::to_string(step.unstable_time) + " s and reset the state; try a smaller sim.timestep (now " +
                      formatNumber(r.config.sim.timestep) + " s) or lower gains";
    r.done = true;
    return;
  }
  ++r.k;
  prepareTick();
}

RunResult Experiment::finish() {
  Run& r = *run_;
  if (r.finished) throw std::logic_error("Experiment::finish: called twice");
  r.finished = true;
  if (!r.done) {
    r.result.status = RunStatus::Cancelled;
    r.result.reason = "stopped before the end at t = " + std::to_string(r.result.sim_time) + " s";
  }
  r.stack->finish(r.metrics->summary().ticks);
  r.metrics->lowerSigmaMin(r.log->drainMinSigmaMin());
  r.result.metrics = r.metrics->summary();
  r.result.warnings = modelWarnings(r.plant);
  if (r.result.status == RunStatus::Ok) {
    for (RunWarning& w : r.health->warnings(r.plant, r.result.metrics)) r.result.warnings.push_back(std::move(w));
  }
  if (const Vehicle* vehicle = r.plant.vehicle()) {
    r.result.vehicle = vehicle->summary(r.plant.data(), r.plant.vehicleLocked());
  }
  r.result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.wall_start).count();
  for (RunObserver* o : r.observers) o->onFinish(r.plant, r.result);
  if (!r.options.out_dir.empty() && r.options.write_summary) {
    writeFileAtomically((std::filesystem::path(r.options.out_dir) / "summary.json").string(),
                        summaryJson(r.config, r.result));
  }
  return r.result;
}

RunResult runExperiment(const Config& config, const RunOptions& options) {
  Experiment experiment(config, options);
  while (!experiment.done()) experiment.advance();
  return experiment.finish();
}

}  // namespace vmsim
