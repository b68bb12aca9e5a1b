#include "core/tasks/task.h"

#include <stdexcept>

namespace vmsim {

Eigen::VectorXd expandGain(const Eigen::VectorXd& gain, int m, const std::string& what) {
  Eigen::VectorXd g;
  if (gain.size() == 1) {
    g = Eigen::VectorXd::Constant(m, gain[0]);
  } else if (gain.size() == m) {
    g = gain;
  } else {
    throw std::invalid_argument(what + ": " + std::to_string(gain.size()) + " gains given, expected 1 or " +
                                std::to_string(m));
  }
  if (m > 0 && !(g.array() > 0).all()) throw std::invalid_argument(what + ": gains must be > 0");
  return g;
}

Task::Task(std::string name, int m, int nzeta, const Eigen::VectorXd& gain, const std::string& what)
    : name_(std::move(name)), nzeta_(nzeta) {
  gain_full_ = expandGain(gain, m, what);
  law_.gain = gain_full_;
  error_.setZero(m);
  feedforward_.setZero(m);
  jacobian_.setZero(m, nzeta);
}

void Task::resizeRows(int m) {
  if (m == dimension()) return;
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
