#include "core/solvers/tracked_extremes.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace vmsim {
namespace {

using Matrix6d = TrackedExtremes::Matrix6d;
using Vector6d = TrackedExtremes::Vector6d;

constexpr int kMaxIterations = 4;
// The share of the tolerance each part of the bound may take (they add up to < 1).
constexpr double kResidualShare = 0.25, kShiftShare = 0.5, kBackwardShare = 0.25;

// Rayleigh quotient iteration from the unit vector *v: its quotient into *mu and the norm of
// its residual G v - mu v into *residual, until that is <= kResidualShare tol |mu|. False when
// it does not get there (or the iteration breaks down).
bool rayleighIterate(const Matrix6d& G, Vector6d* v, double* mu, double* residual) {
  const double target = kResidualShare * TrackedExtremes::kRelativeTolerance;
  for (int it = 0;; ++it) {
    const Vector6d Gv = G * *v;
    *mu = v->dot(Gv);
    *residual = (Gv - *mu * *v).norm();
    if (*residual <= target * std::abs(*mu)) return true;
    if (it == kMaxIterations) return false;
    Matrix6d shifted = G;
    shifted.diagonal().array() -= *mu;
    const Vector6d w = shifted.partialPivLu().solve(*v);
    const double norm = w.norm();
    if (!(norm > 0) || !std::isfinite(norm)) return false;
    *v = w / norm;
  }
}

// Whether sign (G - shift I) is positive definite by Cholesky, with the factorisation's and
// the shift's rounding (kBackwardError (trace(G) + 6 |shift|)) within kBackwardShare tol |mu|.
bool certainlyDefinite(const Matrix6d& G, double shift, double sign, double mu) {
  Matrix6d S = sign * G;
  S.diagonal().array() -= sign * shift;
  const double backward = TrackedExtremes::kBackwardError * (std::abs(G.trace()) + 6 * std::abs(shift));
  if (!(backward <= kBackwardShare * TrackedExtremes::kRelativeTolerance * std::abs(mu))) return false;
  const Eigen::LLT<Matrix6d> llt(S);
  return llt.info() == Eigen::Success;
}

}  // namespace

bool TrackedExtremes::track(const Matrix6d& G, Values* out) {
  if (!seeded_) return false;
  const Eigen::LLT<Matrix6d> llt(G);
  if (llt.info() != Eigen::Success) return false;  // not positive definite (or NaN)
  double mu_min = 0, r_min = 0, mu_max = 0, r_max = 0;
  Vector6d v_min = v_min_, v_max = v_max_;
  if (!rayleighIterate(G, &v_min, &mu_min, &r_min) || !rayleighIterate(G, &v_max, &mu_max, &r_max)) return false;
  if (!(mu_min > 0) || !(mu_max >= mu_min)) return false;
  // No eigenvalue below mu_min (1 - kShiftShare tol), none above mu_max (1 + kShiftShare tol);
  // with the residuals' eigenvalues within kResidualShare tol of each: both within tol.
  const double tol = kRelativeTolerance * kShiftShare;
  if (!certainlyDefinite(G, mu_min * (1 - tol), 1.0, mu_min)) return false;
  if (!certainlyDefinite(G, mu_max * (1 + tol), -1.0, mu_max)) return false;
  v_min_ = v_min;
  v_max_ = v_max;
  out->lambda_min = mu_min;
  out->lambda_max = mu_max;
  out->sqrt_det = llt.matrixLLT().diagonal().prod();
  return true;
}

void TrackedExtremes::seed(const Vector6d& v_min, const Vector6d& v_max) {
  v_min_ = v_min.normalized();
  v_max_ = v_max.normalized();
  seeded_ = v_min_.allFinite() && v_max_.allFinite();
}

}  // namespace vmsim
