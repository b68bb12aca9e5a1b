#include "core/tasks/task.h"

#include <algorithm>

#include "core/expects.h"

namespace vmsim {

Eigen::VectorXd expandGain(const Eigen::VectorXd& gain, int m) {
  VMSIM_EXPECTS(gain.size() == 1 || gain.size() == m, "a gain of 1 entry or one per task row");
  Eigen::VectorXd g = gain.size() == 1 ? Eigen::VectorXd::Constant(m, gain[0]) : gain;
  // K = 0 is the feedforward-only law (controller.gain: 0)
  VMSIM_EXPECTS(m == 0 || (g.array() >= 0).all(), "gains >= 0");
  return g;
}

Task::Task(std::string name, int m, int nzeta, const Eigen::VectorXd& gain) : name_(std::move(name)), nzeta_(nzeta) {
  gain_full_ = expandGain(gain, m);
  law_.gain = gain_full_;
  error_.setZero(m);
  feedforward_.setZero(m);
  jacobian_.setZero(m, nzeta);
}

void Task::swapRows(RowBuffers* b) {
  error_.swap(b->error);  // Eigen swaps the data pointers of dynamic-size objects
  feedforward_.swap(b->feedforward);
  jacobian_.swap(b->jacobian);
  law_.gain.swap(b->gain);
}

void Task::reserveRows(int max_rows) {
  const int current = dimension();
  spare_.assign(static_cast<size_t>(std::max(max_rows, current) + 1), RowBuffers{});
  for (int m = 0; m < static_cast<int>(spare_.size()); ++m) {
    if (m == current) continue;
    RowBuffers& b = spare_[static_cast<size_t>(m)];
    b.error.setZero(m);
    b.feedforward.setZero(m);
    b.gain.setZero(m);
    b.jacobian.setZero(m, nzeta_);
  }
}

void Task::resizeRows(int m) {
  if (m == dimension()) return;
  const size_t cur = static_cast<size_t>(dimension()), next = static_cast<size_t>(m);
  if (cur < spare_.size() && next < spare_.size()) {
    swapRows(&spare_[cur]);   // the current buffers back to their slot (error_ & co. now empty)
    swapRows(&spare_[next]);  // the m-row buffers in
    error_.setZero();
    feedforward_.setZero();
    jacobian_.setZero();
    return;
  }
  error_.setZero(m);
  feedforward_.setZero(m);
  jacobian_.setZero(m, nzeta_);
  law_.gain.resize(m);
}

void Task::commandedVelocity(Eigen::VectorXd* x) const {
  // x = sigma_d_dot + K e
  law_.commandedTaskVelocity(feedforward_, error_, x);
}

}  // namespace vmsim
