// The experiment loop: one run of the pipeline (config -> plant -> control ticks -> outputs).
// Each control tick k (t_k = k * timestep * control_every, k = 0..N):
//   target at t_k -> e = sigma_d - sigma, sigma_d_dot -> J -> x_dot = sigma_d_dot + K e
//   -> zeta = J# x_dot -> velocity limits -> log row -> apply over one control period
//   (kinematic: exact integration; dynamic: control_every mj_steps with the low-level loop).
// Renders and sweeps attach observers; there is no second code path.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/config.h"
#include "core/solver.h"
#include "core/target.h"
#include "core/task_space.h"
#include "core/tracking_metrics.h"
#include "core/vehicle_pose.h"
#include "sim/log_columns.h"
#include "sim/planar_workspace.h"
#include "sim/plant.h"

namespace vmsim {

// What one control tick computed, for observers (state at time t, before it is applied).
struct TickRecord {
  double t = 0;
  TargetState target;
  Frame ee;
  double pos_err = 0;        // |p_d - p| [m]
  double ori_err = 0;        // |rotvec(R_d R^T)| [rad]
  const Eigen::VectorXd* zeta = nullptr;  // nzeta, after limits
  double sigma_min = 0, manipulability = 0, condition = 0;
  SolveStatus status = SolveStatus::Ok;
  bool saturated = false;
};

struct RunResult;

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void onStart(const Plant&, const Config&) {}
  virtual void onTick(const Plant&, const TickRecord&) {}
  virtual void onFinish(const Plant&, const RunResult&) {}
};

struct RunOptions {
  std::string out_dir;                  // where log.csv and summary.json go; "" = write nothing
  bool write_log = true;
  bool write_summary = true;
  std::vector<RunObserver*> observers;
  const std::atomic<bool>* cancel = nullptr;  // set -> the run stops at the next tick
};

enum class RunStatus { Ok, Diverged, Cancelled };
const char* toString(RunStatus s);

// What the vehicle did (present only with vehicle.type != none).
struct VehicleSummary {
  bool present = false;
  std::string type;               // floating | wheeled
  bool locked = false;
  Vector6d final_pose = Vector6d::Zero();  // eta = [x y z roll pitch yaw] (m, rad) at the end
  double distance = 0;            // [m] path length of its reference point (origin / axle midpoint),
                                  // summed over control ticks
  double peak_lateral_slip = 0;   // wheeled: max |lateral speed of the axle midpoint| [m/s],
                                  // sampled every physics step (dynamic) or tick (kinematic)
};

struct RunResult {
  RunStatus status = RunStatus::Ok;
  std::string reason;           // why it diverged / was cancelled
  TrackingSummary metrics;
  long physics_steps = 0;
  double sim_time = 0;          // [s] reached
  double wall_time = 0;         // [s]
  std::vector<std::string> dof_names;
  VehicleSummary vehicle;
  std::optional<PlanarWorkspace> workspace;  // planar revolute arm on a fixed base (at q0)
  std::vector<LogColumn> log_columns;        // of log.csv (sim/log_columns.h), for summary.json
};

// Runs the experiment. Throws ConfigError / std::runtime_error for bad input; a diverging
// simulation is a result (status Diverged), not an exception.
RunResult runExperiment(const Config& config, const RunOptions& options);

// config.effective.yaml: effectiveConfigYaml() with a header naming the vmsim and MuJoCo
// versions, the source file and the --set overrides.
std::string effectiveConfigHeaderAndYaml(const Config& config);

// summary.json text for a result (stable key order; NaN -> null).
std::string summaryJson(const Config& config, const RunResult& result);

}  // namespace vmsim
