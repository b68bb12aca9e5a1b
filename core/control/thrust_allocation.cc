#include "core/control/thrust_allocation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "core/expects.h"

namespace vmsim {
namespace {

// A step component this small (relative) is rounding (of the large-rho terms): the iterate
// is a stationary point.
constexpr double kStepTolerance = 1e-9;
// A bound multiplier of the wrong sign below this (relative to its terms) is rounding too.
constexpr double kMultiplierTolerance = 1e-9;

}  // namespace

ThrustAllocator::ThrustAllocator(const Eigen::MatrixXd& B_S, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                 const Eigen::VectorXd& weights)
    : B_(B_S) {
  const Eigen::Index k = B_S.rows(), m = B_S.cols(), n = m + 1;
  VMSIM_EXPECTS(lo.size() == m && hi.size() == m && weights.size() == m, "one bound pair and weight per thruster");
  VMSIM_EXPECTS(k >= 1 && k <= m, "at most as many commanded DOFs as thrusters");
  VMSIM_EXPECTS((lo.array() <= 0).all() && (hi.array() >= 0).all(), "every range contains zero");
  VMSIM_EXPECTS((weights.array() > 0).all(), "positive weights");
  const Eigen::VectorXd w_inv = weights.cwiseInverse();
  const Eigen::MatrixXd M = B_S * w_inv.asDiagonal() * B_S.transpose();
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
  VMSIM_EXPECTS(ldlt.info() == Eigen::Success && ldlt.isPositive() && (ldlt.vectorD().array() > 1e-12 * M.norm()).all(),
                "B_S has full row rank");
  pinv_ = (ldlt.solve(B_S * w_inv.asDiagonal())).transpose();
  lower_.resize(n);
  upper_.resize(n);
  weights_.resize(n);
  lower_ << lo, 0.0;
  upper_ << hi, 1.0;
  weights_ << weights, 0.0;
  x_ = Eigen::VectorXd::Zero(n);
  p_ = Eigen::VectorXd::Zero(n);
  lambda_ = Eigen::VectorXd::Zero(k);
  rhs_ = Eigen::VectorXd::Zero(n + k);
  kkt_ = Eigen::MatrixXd::Zero(n + k, n + k);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n + k);
  fixed_ = Eigen::Matrix<bool, Eigen::Dynamic, 1>::Constant(n, false);
}

// The KKT system of min q(x + p) s.t. A (x + p) = 0, p_i = 0 for fixed i, with
// q = 1/2 u^T W u - rho s and A = [B_S, -w]:  H p + A^T lambda = -grad q (free rows),
// A p = -A x (which also removes the rounding of earlier steps).
void ThrustAllocator::solveStep(const Eigen::Ref<const Eigen::VectorXd>& w, double rho, bool project) {
  const Eigen::Index k = B_.rows(), m = B_.cols(), n = m + 1;
  kkt_.setZero();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (fixed_(i)) {
      kkt_(i, i) = 1.0;
      rhs_(i) = 0.0;
      continue;
    }
    kkt_(i, i) = project ? 1.0 : weights_(i);  // project: min |p|^2 s.t. the equality
    rhs_(i) = project ? 0.0 : i < m ? -weights_(i) * x_(i) : rho;
    for (Eigen::Index r = 0; r < k; ++r) {
      const double a = i < m ? B_(r, i) : -w(r);
      kkt_(i, n + r) = a;
      kkt_(n + r, i) = a;
    }
  }
  for (Eigen::Index r = 0; r < k; ++r) rhs_(n + r) = w(r) * x_(m) - B_.row(r).dot(x_.head(m));
  lu_.compute(kkt_);
  rhs_ = lu_.solve(rhs_);
  p_ = rhs_.head(n);
  lambda_ = rhs_.tail(k);
}

// Bound multipliers mu_i = (grad q + A^T lambda)_i: >= 0 at a lower bound, <= 0 at an upper one.
int ThrustAllocator::releasable(const Eigen::Ref<const Eigen::VectorXd>& w, double rho) const {
  const Eigen::Index m = B_.cols(), n = m + 1;
  int worst = -1;
  double worst_value = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!fixed_(i)) continue;
    const double grad = i < m ? weights_(i) * x_(i) : -rho;
    const double at = i < m ? B_.col(i).dot(lambda_) : -w.dot(lambda_);
    const double mu = grad + at;
    const double signed_mu = x_(i) == upper_(i) ? -mu : mu;  // >= 0 when the bound is right
    const double scale = std::abs(grad) + std::abs(at) + std::numeric_limits<double>::min();
    if (signed_mu / scale < -kMultiplierTolerance && signed_mu / scale < worst_value) {
      worst = static_cast<int>(i);
      worst_value = signed_mu / scale;
    }
  }
  return worst;
}

bool ThrustAllocator::moveAlongStep() {
  const Eigen::Index n = x_.size();
  double alpha = 1.0;
  Eigen::Index block = -1;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (fixed_(i) || p_(i) == 0.0) continue;
    const double bound = p_(i) < 0 ? lower_(i) : upper_(i);
    if (std::abs(p_(i)) <= std::abs(bound - x_(i))) continue;  // reaches x + p before the bound
    const double a = std::max(0.0, (bound - x_(i)) / p_(i));
    if (a < alpha) {
      alpha = a;
      block = i;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!fixed_(i)) x_(i) += alpha * p_(i);
  }
  if (block < 0) return false;
  x_(block) = p_(block) < 0 ? lower_(block) : upper_(block);
  fixed_(block) = true;
  return true;
}

// The active set found (s snapped to 1 when within the step tolerance of it), the smallest correction
// (free commands, and s when free) that makes B_S u = s w exact to rounding: the large-rho
// steps leave an error of about rho times the rounding unit in the equality.
void ThrustAllocator::polish(const Eigen::Ref<const Eigen::VectorXd>& w) {
  const Eigen::Index n = x_.size();
  const bool full = x_(n - 1) >= 1.0 - 2 * kStepTolerance;
  if (full) x_(n - 1) = 1.0;
  solveStep(w, 0.0, true);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!fixed_(i)) x_(i) = std::clamp(x_(i) + p_(i), lower_(i), upper_(i));
  }
  if (full) x_(n - 1) = 1.0;  // the projection's move of s is rounding (|w| 1e-16 in the wrench)
}

AllocationResult ThrustAllocator::allocate(const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::Ref<Eigen::VectorXd> u) {
  VMSIM_EXPECTS(w.size() == B_.rows() && u.size() == B_.cols(), "w has k entries, u m");
  const Eigen::Index m = B_.cols(), n = m + 1;
  AllocationResult r;
  auto inRange = [&](Eigen::Index i, double v) { return v >= lower_(i) && v <= upper_(i); };
  u.noalias() = pinv_ * w;
  bool fits = true;
  double s0 = 1.0, cost = 0.0, box = 0.0;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (!inRange(i, u(i))) {
      fits = false;
      s0 = std::min(s0, (u(i) > 0 ? upper_(i) : lower_(i)) / u(i));
    }
    cost += weights_(i) * u(i) * u(i);
    const double reach = std::max(std::abs(lower_(i)), std::abs(upper_(i)));
    if (std::isfinite(reach)) box += weights_(i) * reach * reach;
  }
  if (!fits) {
    x_.head(m) = s0 * u;
    x_(m) = s0;
    fixed_.setConstant(false);
    const double rho = 1e3 * (1.0 + cost + box);  // far above the marginal cost dV/ds ~ 2 V
    for (r.iterations = 1; r.iterations <= 4 * static_cast<int>(n) + 10; ++r.iterations) {
      solveStep(w, rho);
      bool small = true;
      for (Eigen::Index i = 0; i < n; ++i) small = small && std::abs(p_(i)) <= kStepTolerance * (1.0 + std::abs(x_(i)));
      if (!small) {
        moveAlongStep();
        continue;
      }
      for (Eigen::Index i = 0; i < n; ++i) x_(i) = std::clamp(x_(i) + p_(i), lower_(i), upper_(i));
      const int j = releasable(w, rho);
      if (j < 0) break;
      fixed_(j) = false;
    }
    polish(w);
    u = x_.head(m);
    r.scale = x_(m);
  }
  for (Eigen::Index i = 0; i < m; ++i) r.at_bound = r.at_bound || u(i) == lower_(i) || u(i) == upper_(i);
  return r;
}

}  // namespace vmsim
