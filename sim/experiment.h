// The experiment loop: one run of the pipeline (config -> plant -> control ticks -> outputs).
// Each control tick k (t_k = k * timestep * control_every, k = 0..N):
//   target at t_k -> plant state (ee, J) -> controller (e = sigma_d - sigma,
//   x_dot = sigma_d_dot + K e, zeta = J# x_dot, velocity limits) -> observers (log.csv row,
//   renderer, ...) -> Plant::step(zeta, control period). docs/architecture.md has the files.
// Renders and sweeps attach observers; there is no second code path.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/config/config.h"
#include "core/control/target.h"
#include "core/control/tracking_metrics.h"
#include "core/kinematics/task_space.h"
#include "core/kinematics/vehicle_pose.h"
#include "core/solvers/solver.h"
#include "sim/log/log_columns.h"
#include "sim/planar_workspace.h"
#include "sim/plant.h"
#include "sim/run_health.h"
#include "sim/tick_record.h"

namespace vmsim {

struct RunResult;

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void onStart(const Plant&, const Config&) {}
  virtual void onTick(const Plant&, const TickRecord&) {}
  virtual void onFinish(const Plant&, const RunResult&) {}
};

class ModelCache;

struct RunOptions {
  std::string out_dir;  // where log.csv and summary.json go; "" = write nothing
  bool write_log = true;
  bool write_summary = true;
  std::vector<RunObserver*> observers;
  const std::atomic<bool>* cancel = nullptr;  // set -> the run stops at the next tick
  bool allow_large = false;                   // skip the run-size limits (core/config/run_size.h, --allow-large)
  // Compiled models shared across runs (sweeps, bench): the run copies its model from here
  // instead of compiling it again (sim/model/model_cache.h). nullptr = compile.
  ModelCache* models = nullptr;
  // Dynamic mode: each physics step's inputs are appended here (vmsim bench's replay).
  StepInputRecorder* step_inputs = nullptr;
};

enum class RunStatus { Ok, Diverged, Cancelled };
const char* toString(RunStatus s);

// What the run took from the model: the end effector, the chain, the initial keyframe and
// (dynamic mode) the drive of the joints (docs/models.md).
struct ModelUse {
  std::string end_effector;               // "site 'ee'", "body 'tool0' + [0 0 0.1] m"
  std::vector<std::string> uncontrolled;  // hinge/slide joints off the default chain
  std::string keyframe, keyframe_source;  // empty: no keyframe
  bool dynamic = false;
  std::string drive_requested, drive_used;      // dynamic mode: auto|actuators|torque, actuators|torque
  std::vector<std::string> drive_actuators;     // "joint: actuator (kind)" when the actuators drive
  std::vector<std::string> switched_off, held;  // actuator names
};

// One task of the stack (present with more than one task): its error norm over the run.
struct TaskErrorSummary {
  std::string name;
  double rms_error = 0, final_error = 0;  // of errorNorm() (core/tasks/task.h), task units
};

struct RunResult {
  RunStatus status = RunStatus::Ok;
  std::string reason;  // why it diverged / was cancelled
  TrackingSummary metrics;
  long physics_steps = 0;
  double sim_time = 0;   // [s] reached
  double wall_time = 0;  // [s]
  std::vector<std::string> dof_names;
  int log_column_count = 0;  // columns of log.csv for this plant (written or not)
  VehicleSummary vehicle;
  ModelUse model;
  std::vector<TaskErrorSummary> tasks;  // empty for a one-task stack
  bool ranges = false;                  // the range guarantee was on (limited controlled joints)
  long joint_limit_ticks = 0;           // ticks where it reduced the command
  // Per vehicle_altitude / obstacle task: its smallest distance over the run [m] (+inf: never
  // in range), its bound [m], and the ticks where the clearance guarantee scaled the command.
  struct Clearance {
    std::string task;
    double min_distance = 0, bound = 0;
  };
  std::vector<Clearance> clearances;
  long clearance_guard_ticks = 0;
  double min_joint_margin = 0;               // closest approach to a range end [rad | m]; < 0: outside
  std::optional<PlanarWorkspace> workspace;  // planar revolute arm on a fixed base (at q0)
  std::vector<LogColumnInfo> log_columns;    // of log.csv (sim/log/run_log.h), for summary.json
  // What a user must know although the status is ok: the model's rewrites, the drive's notes,
  // the measured conditions of sim/run_health.h. Printed once by the CLI (not with -q).
  std::vector<RunWarning> warnings;
};

// One run, tick by tick: runExperiment is `Experiment e(config, options); while (!e.done())
// e.advance(); return e.finish();`, and a caller that computes its own command (the Python
// binding's Simulation) calls advance(zeta) instead. The constructor does the set-up
// (run-size checks, outputs, observers' onStart) and prepares tick 0; each advance ends the
// current tick (observers, metrics, stop conditions, Plant::step over one control period) and
// prepares the next: target -> plant state -> the built-in controller's command.
// Throws as runExperiment; `config` and `options` are copied.
class Experiment {
 public:
  Experiment(const Config& config, const RunOptions& options);
  ~Experiment();
  Experiment(const Experiment&) = delete;
  Experiment& operator=(const Experiment&) = delete;

  // The last tick has been recorded, or a stop condition ended the run.
  bool done() const;
  // The prepared tick (valid until advance; meaningless once done()):
  long tickIndex() const;  // k
  double time() const;     // t_k [s]
  const Plant& plant() const;
  const RateController& controller() const;  // its tasks hold this tick's e, J and feedforward
  const TargetState& target() const;
  const Eigen::VectorXd& armPositions() const;  // n_arm
  const RateCommand& command() const;           // the built-in law's command (before the clearance guarantee)
  const Eigen::VectorXd& builtinZeta() const;   // what advance() applies: command() after the guarantee
  const Eigen::VectorXd& lastZeta() const;      // the command held over the last period (zero at k = 0)
  double controlPeriod() const;                 // [s]

  // Ends the tick with builtinZeta().
  void advance();
  // Ends the tick with `zeta` (nzeta) applied as given: no velocity limits or guarantees; the
  // log's limit_scale is 1 and its flags false; the solve status is the built-in solver's
  // verdict on this tick's Jacobian. Throws std::invalid_argument for a wrong size.
  void advance(const Eigen::VectorXd& zeta);
  // Writes the outputs and returns the result. Before done(): the run ends as Cancelled at
  // the last recorded tick. Once only (std::logic_error after).
  RunResult finish();

 private:
  struct Run;
  std::unique_ptr<Run> run_;
  void prepareTick();
  void endTick(bool builtin);
};

// Runs the experiment. Throws ConfigError / std::runtime_error for bad input (a run over the
// size limits of core/config/run_size.h is refused before anything is written); a diverging
// simulation is a result (status Diverged), not an exception.
RunResult runExperiment(const Config& config, const RunOptions& options);

// config.effective.yaml: effectiveConfigYaml() with a header naming the vmsim and MuJoCo
// versions, the source file and the --set overrides.
std::string effectiveConfigHeaderAndYaml(const Config& config);

}  // namespace vmsim
