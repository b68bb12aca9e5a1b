#include "core/tasks/inequality_task.h"

#include <algorithm>
#include <cmath>

#include "core/expects.h"
#include "core/tasks/activation.h"

namespace vmsim {

InequalityTask::InequalityTask(std::string name, int candidates, const TaskModel& model, const Eigen::VectorXd& gain,
                               ActivationMode mode)
    : Task(std::move(name), candidates, model.nzeta, gain), mode_(mode), candidates_(candidates) {
  d_.setZero(candidates);
  bound_.setZero(candidates);
  margin_.setOnes(candidates);
  g_.setZero(candidates, model.nzeta);
  e_.setZero(candidates);
  a_.setZero(candidates);
  active_.assign(static_cast<size_t>(candidates), false);
  weight_rows_.resize(static_cast<size_t>(candidates) + 1);
  for (int m = 0; m <= candidates; ++m) weight_rows_[static_cast<size_t>(m)].setZero(m);
  resizeRows(0);
  reserveRows(candidates);  // every active set size swaps in without allocating
}

void InequalityTask::update(const TaskInputs& in) {
  measure(in);
  double depth2 = 0;
  for (int r = 0; r < candidates_; ++r) {
    VMSIM_EXPECTS(margin_[r] > 0, "an inequality row's margin > 0");
    e_[r] = bound_[r] + margin_[r] - d_[r];
    a_[r] = smoothActivation(e_[r] / margin_[r]);
    if (inMargin(r)) depth2 += e_[r] * e_[r];
    if (mode_ == ActivationMode::Smooth) active_[static_cast<size_t>(r)] = a_[r] > 0;
  }
  depth_norm_ = std::sqrt(depth2);
  fillRows();
}

bool InequalityTask::violates(int r, const Eigen::VectorXd& zeta) const {
  return inMargin(r) && g_.row(r).dot(zeta) < gain_full_[r] * e_[r];
}

void InequalityTask::deactivateAll() {
  if (mode_ == ActivationMode::Smooth) return;  // the rows follow the positions alone
  active_.assign(active_.size(), false);
  fillRows();
}

bool InequalityTask::addViolated(const Eigen::VectorXd& zeta) {
  if (mode_ == ActivationMode::Smooth) return false;
  bool changed = false;
  for (int r = 0; r < candidates_; ++r) {
    const size_t k = static_cast<size_t>(r);
    if (!active_[k] && violates(r, zeta)) active_[k] = changed = true;
  }
  if (changed) fillRows();
  return changed;
}

bool InequalityTask::activate(const Eigen::VectorXd& zeta_free) {
  if (mode_ == ActivationMode::Smooth) return false;
  const bool had_any = dimension() > 0;
  if (had_any) deactivateAll();
  return addViolated(zeta_free) || had_any;
}

bool InequalityTask::grow(const Eigen::VectorXd& zeta) { return addViolated(zeta); }

double InequalityTask::activationLevel() const {
  if (mode_ == ActivationMode::Switch) return dimension() > 0 ? 1.0 : 0.0;
  return candidates_ > 0 ? a_.maxCoeff() : 0.0;
}

void InequalityTask::fillRows() {
  int m = 0;
  for (bool a : active_) m += a ? 1 : 0;
  resizeRows(m);
  Eigen::VectorXd& w = weight_rows_[static_cast<size_t>(m)];
  int row = 0;
  for (int r = 0; r < candidates_; ++r) {
    if (!active_[static_cast<size_t>(r)]) continue;
    // e_r = b_r + m_r - d_r;  J_r = g_r;  x_r = K_r e_r
    error_[row] = e_[r];
    law_.gain[row] = gain_full_[r];
    jacobian_.row(row) = g_.row(r);
    w[row] = a_[r];
    ++row;
  }
}

}  // namespace vmsim
