// What a run's status cannot say: measured conditions a user must know although the run
// finished "ok" (docs/reliability.md, "Warnings"). Sampled at every control tick; at the end
// each condition that held becomes a RunWarning (summary.json `warnings`, the printed summary):
//   not_settled     the end-effector error never stayed below metrics.settle_threshold;
//   velocity_loop   dynamic mode: a low-level loop (arm joints, vehicle nu, wheels through nu)
//                   off its command, |measured - commanded| > kLoopRelative |commanded| +
//                   kLoopFloor on some DOF, for longer than kLoopSeconds in a row;
//   contact         dynamic mode: a contact the controller does not model (a robot geom other
//                   than a wheel touching anything, or two robot geoms touching; a frictionless,
//                   condim 1, caster of a wheeled base carries weight only and is not counted)
//                   at more than kContactTicks control ticks; on a wheeled base, a non-wheel
//                   chassis geom with friction on the ground is named a dragging caster;
//   saturation      dynamic mode: an actuator vmsim drives at its ctrlrange end, or a joint
//                   torque at low_level.torque_limit, for more than kSaturationFraction of the
//                   ticks or longer than kSaturationSeconds in a row.
// Sized at construction; sampleTick does not allocate.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/config/config.h"
#include "core/control/tracking_metrics.h"
#include "sim/plant.h"

namespace vmsim {

struct RunWarning {
  std::string kind;     // not_settled | velocity_loop | contact | saturation | model_rewrite | drive
  std::string message;  // one line
};

class RunHealth {
 public:
  static constexpr double kLoopRelative = 0.2;        // of |commanded|
  static constexpr double kLoopFloor = 0.02;          // [rad/s | m/s]
  static constexpr double kLoopSeconds = 0.5;         // [s] in a row
  static constexpr long kContactTicks = 5;            // control ticks
  static constexpr double kSaturationFraction = 0.2;  // of the ticks
  static constexpr double kSaturationSeconds = 1.0;   // [s] in a row

  RunHealth(const Plant& plant, const Config& config);
  // The state at tick time t (kinematics up to date); zeta_held: the command of the period
  // that just ended (null at the first tick).
  void sampleTick(const Plant& plant, double t, const Eigen::VectorXd* zeta_held);
  // The conditions that held over the run.
  std::vector<RunWarning> warnings(const Plant& plant, const TrackingSummary& metrics) const;

 private:
  // A condition's stretch: how long it held in a row, the longest, how many ticks in all.
  struct Stretch {
    double start = -1, longest = 0, worst = 0, worst_t = 0;
    long ticks = 0;
    int worst_dof = -1;
    void sample(bool on, double t, double dt);
  };
  void sampleLoops(const Plant& plant, double t, const Eigen::VectorXd& zeta_held);
  void sampleContacts(const Plant& plant, double t);
  void sampleSaturation(const Plant& plant, double t);
  std::string dofName(int i) const;

  double dt_;
  bool dynamic_;
  double settle_threshold_;
  double torque_limit_;
  bool torque_loop_ = false;
  std::vector<std::string> dof_names_;
  std::vector<int> driven_actuators_;  // actuators vmsim sets (the arm's when they drive it, the vehicle's)
  std::vector<char> robot_body_, arm_body_, wheel_body_;  // per body: the vehicle's and the arm's, the arm's, wheels
  bool wheeled_ = false;
  Eigen::VectorXd measured_;  // nzeta: [nu; q_dot_arm] measured
  Stretch loop_, saturation_, contact_;
  int contact_geom_ = -1, contact_other_ = -1;  // the first unmodelled contact's pair
  bool caster_drag_ = false;
  long ticks_ = 0;
};

}  // namespace vmsim
