// The shape every inequality (set-based) task shares: k candidate rows, each a distance-like
// value d_r that must stay >= its bound b_r, with a margin m_r > 0 above the bound in which the
// row acts, a row g_r of its Jacobian over zeta (d_r_dot = g_r zeta) and a gain K_r:
//   error e_r = b_r + m_r - d_r (> 0 inside the margin), reference x_r = K_r e_r (back out),
//   J_r = g_r.
// Joint ranges (d = q - lo or hi - q), the vehicle's altitude and obstacle clearances are such
// tasks (core/tasks/*_task.h); a subclass measures d, b, m and g in measure().
// Activation (`activation:`, core/choices.h):
//   smooth (the default): the rows with d_r < b_r + m_r take part, weighted by
//     a_r = smoothActivation(e_r / m_r) (core/tasks/activation.h); the priority scheme solves
//     such a level with the regularised inversion of docs/task_priority.md, so the command is
//     continuous as a row enters or leaves;
//   switch: a row inside its margin takes part as an equality (weight 1) only when the
//     command the stack gives without it breaks g_r zeta >= K_r e_r (activate), or the command
//     with the rows chosen so far does (grow).
// errorNorm() = |e| over the rows inside their margins (how deep the robot is in them).
// Buffers of every row count 0..k are reserved (core/tasks/task.h): update() does not allocate.
#pragma once

#include <vector>

#include "core/choices.h"
#include "core/tasks/task.h"

namespace vmsim {

class InequalityTask : public Task {
 public:
  int maxDimension() const override { return candidates_; }
  void update(const TaskInputs& in) final;
  double errorNorm() const override { return depth_norm_; }
  bool setBased() const override { return true; }
  bool smooth() const override { return mode_ == ActivationMode::Smooth; }
  const Eigen::VectorXd* activation() const override {
    return mode_ == ActivationMode::Smooth ? &weight_rows_[static_cast<size_t>(dimension())] : nullptr;
  }
  void deactivateAll() override;
  bool activate(const Eigen::VectorXd& zeta_free) override;
  bool grow(const Eigen::VectorXd& zeta) override;
  // The largest activation of the rows (0..1; switch mode: 1 when a row takes part).
  double activationLevel() const override;
  int activeCount() const override { return dimension(); }
  // Candidate r: its value, its error (> 0 inside the margin) and whether it takes part.
  double value(int r) const { return d_[r]; }
  double smallestValue() const { return d_.size() ? d_.minCoeff() : 1e300; }
  double bound(int r) const { return bound_[r]; }
  bool isActive(int r) const { return active_[static_cast<size_t>(r)]; }

 protected:
  // k candidate rows; gain: 1 entry or k.
  InequalityTask(std::string name, int candidates, const TaskModel& model, const Eigen::VectorXd& gain,
                 ActivationMode mode);
  // Fills value_(r), bound_(r), margin_(r) and the rows g_ (k x n) at this tick.
  virtual void measure(const TaskInputs& in) = 0;

  Eigen::VectorXd d_, bound_, margin_;  // k: values, bounds, margins
  Eigen::MatrixXd g_;                   // k x n: d_dot = g zeta

 private:
  bool inMargin(int r) const { return e_[r] > 0; }
  bool violates(int r, const Eigen::VectorXd& zeta) const;  // g_r zeta < K_r e_r
  bool addViolated(const Eigen::VectorXd& zeta);
  void fillRows();

  ActivationMode mode_;
  int candidates_;
  Eigen::VectorXd e_, a_;     // k: errors and activations of all candidates
  std::vector<bool> active_;  // k
  double depth_norm_ = 0;
  std::vector<Eigen::VectorXd> weight_rows_;  // [m]: the activations of m rows taking part (no allocation)
};

}  // namespace vmsim
