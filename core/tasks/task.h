// The task interface of the priority stack (docs/task_priority.md). A task i has an error
// e_i = sigma_i,d - sigma_i (m_i), a Jacobian J_i over the quasi-velocities zeta (m_i x n,
// sigma_i_dot = J_i zeta), a feedforward sigma_i,d_dot (m_i; zero where it has no moving
// reference) and a gain K_i = diag(gain) > 0 [1/s]; its commanded task velocity is the seeds'
// resolved-rate law x_i = sigma_i,d_dot + K_i e_i (core/control/resolved_rate.h).
// A set-based task (joint_limits) is an inequality: only its active rows take part, and the
// priority scheme (core/control/task_priority.h) asks it which rows to activate.
// Sizes: n = nzeta = nnu + n_arm, zeta = [nu; q_arm_dot]. Buffers are sized at construction;
// update() does not allocate: a set-based task keeps buffers of every row count from 0 to
// maxDimension() (reserveRows) and swaps them in when its active set changes.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/control/resolved_rate.h"
#include "core/control/target.h"
#include "core/kinematics/geometric_jacobian.h"
#include "core/kinematics/task_space.h"

namespace vmsim {

// What a task reads at one control tick (all owned by the caller, valid during update()).
// Distances the simulator measured for a task (vehicle_altitude, obstacle; sim/distance_sensors.h):
// one value per row [m] (+inf where nothing is in range) and their Jacobian over zeta
// (d_dot = J zeta, rows x n).
struct SensedDistances {
  Eigen::VectorXd d;
  Eigen::MatrixXd J;
};

struct TaskInputs {
  const Matrix6Xd* ee_jacobian = nullptr;                   // 6 x n twist Jacobian at the ee (world, linear first)
  Frame ee;                                                 // measured end-effector frame (world)
  TargetState target;                                       // desired end-effector state
  const Eigen::VectorXd* q_arm = nullptr;                   // n_arm arm joint positions [rad | m]
  Eigen::Matrix3d vehicle_R = Eigen::Matrix3d::Identity();  // vehicle frame (when nnu > 0)
  const std::vector<SensedDistances>* sensed = nullptr;     // by TaskParams::sensor
};

// The model facts a task is built against (fixed for a run).
struct TaskModel {
  int nzeta = 0;               // n
  int nnu = 0;                 // vehicle DOFs first in zeta (0: fixed base or locked vehicle)
  bool floating = false;       // the vehicle is a floating base (all 6 rotations and translations)
  Eigen::VectorXd q0;          // n_arm initial arm positions
  std::vector<bool> revolute;  // n_arm: hinge (true) or slide (false)
  int narm() const { return nzeta - nnu; }
};

class Task {
 public:
  virtual ~Task() = default;
  // The task's name in logs and summaries ("ee", "posture", ...), unique within a stack.
  const std::string& name() const { return name_; }
  void setName(std::string name) { name_ = std::move(name); }
  // Rows taking part now (set-based: the active rows, 0..maxDimension()).
  int dimension() const { return static_cast<int>(error_.size()); }
  virtual int maxDimension() const { return dimension(); }

  // Computes error, Jacobian and feedforward at the current state.
  virtual void update(const TaskInputs& in) = 0;

  const Eigen::VectorXd& error() const { return error_; }              // e (dimension())
  const Eigen::MatrixXd& jacobian() const { return jacobian_; }        // J (dimension() x n)
  const Eigen::VectorXd& feedforward() const { return feedforward_; }  // sigma_d_dot (dimension())
  // x = sigma_d_dot + K e (dimension()).
  void commandedVelocity(Eigen::VectorXd* x) const;
  // The error norm that is logged (err_<name>): |e| by default.
  virtual double errorNorm() const { return error_.norm(); }

  // Set-based tasks only. activate() picks the active rows for the command zeta_free that
  // the stack gives without this task's rows; grow() adds rows that the command zeta would
  // drive the wrong way. Both return true when the active set changed (update() again).
  virtual bool setBased() const { return false; }
  // Set-based tasks with smooth activation: the weights in (0, 1] of the rows taking part
  // (dimension()), which the priority scheme's regularised inversion uses; else null.
  virtual bool smooth() const { return false; }
  virtual const Eigen::VectorXd* activation() const { return nullptr; }
  // Set-based tasks: the largest activation of their rows, 0..1 (logged activation_<task>).
  virtual double activationLevel() const { return 0.0; }
  virtual void deactivateAll() {}
  virtual bool activate(const Eigen::VectorXd& /*zeta_free*/) { return false; }
  virtual bool grow(const Eigen::VectorXd& /*zeta*/) { return false; }
  virtual int activeCount() const { return dimension(); }

 protected:
  // gain: size 1 (scalar) or m, each >= 0 (asserted).
  Task(std::string name, int m, int nzeta, const Eigen::VectorXd& gain);
  void resizeRows(int m);  // set-based tasks: change the number of rows taking part (zeroed)
  // Set-based tasks: preallocates the buffers of every row count 0..max_rows, so that
  // resizeRows() only swaps pointers (no allocation in the tick).
  void reserveRows(int max_rows);

  std::string name_;
  ResolvedRateLaw law_;        // gain (m), feedforward on, open loop off by default
  Eigen::VectorXd gain_full_;  // the gain over all rows (maxDimension)
  Eigen::VectorXd error_, feedforward_;
  Eigen::MatrixXd jacobian_;
  int nzeta_;

 private:
  // reserveRows: spare_[m] holds the buffers of m rows, except for the current row count,
  // whose buffers are error_, feedforward_, jacobian_, law_.gain (its slot is empty).
  struct RowBuffers {
    Eigen::VectorXd error, feedforward, gain;
    Eigen::MatrixXd jacobian;
  };
  void swapRows(RowBuffers* b);
  std::vector<RowBuffers> spare_;
};

// Expands a gain list of size 1 or m to m entries (each >= 0; asserted).
Eigen::VectorXd expandGain(const Eigen::VectorXd& gain, int m);

}  // namespace vmsim
