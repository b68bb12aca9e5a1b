#include "core/solvers/solver_sdls.h"

#include <algorithm>
#include <cmath>

namespace vmsim {

namespace {

// The rows of J in blocks of 3 where they come in threes (position, orientation), else one.
Eigen::Index blockRows(Eigen::Index m) { return m % 3 == 0 ? 3 : m; }

// w scaled so that its largest |w_j| is at most d.
template <typename V>
void clampMaxAbs(V* w, double d) {
  const double largest = w->cwiseAbs().maxCoeff();
  if (largest > d) *w *= d / largest;
}

}  // namespace

void SdlsSolver::solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) {
  const Eigen::Index m = J.rows(), n = J.cols(), block = blockRows(m);
  svd_.compute(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd_.singularValues();
  const Eigen::MatrixXd& U = svd_.matrixU();
  const Eigen::MatrixXd& V = svd_.matrixV();
  rho_.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {  // rho_j = sum_k |J^(k)_j|
    double r = 0;
    for (Eigen::Index k = 0; k < m; k += block) r += J.col(j).segment(k, block).norm();
    rho_[j] = r;
  }
  out->zeta.setZero(n);
  const double gamma_max = options_.sdls_gamma_max;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (!(s[i] > 0)) continue;
    double N = 0;
    for (Eigen::Index k = 0; k < m; k += block) N += U.col(i).segment(k, block).norm();
    const double M = V.col(i).cwiseAbs().dot(rho_) / s[i];
    const double gamma = M > 0 ? std::min(1.0, N / M) * gamma_max : gamma_max;
    phi_ = (U.col(i).dot(x_dot) / s[i]) * V.col(i);
    clampMaxAbs(&phi_, gamma);
    out->zeta += phi_;
  }
  clampMaxAbs(&out->zeta, gamma_max);
  if (!out->zeta.allFinite()) out->zeta.setZero(n);
  const double sigma_min = s.size() ? s.minCoeff() : 0.0;
  out->status = sigma_min < options_.singular_threshold ? SolveStatus::Degraded : SolveStatus::Ok;
}

}  // namespace vmsim
