// Selectively damped least squares (Buss & Kim 2005), in velocity form: with J = U S V^T,
//   for each singular value sigma_i > 0:
//     alpha_i = u_i^T x_dot,
//     N_i = sum_k |u_i^(k)|        (k: the task's blocks of 3 rows, e.g. position and
//                                    orientation of a pose task; one block otherwise),
//     M_i = sigma_i^-1 sum_j |v_ji| rho_j,  rho_j = sum_k |J^(k)_j| (column j's block norms),
//     gamma_i = min(1, N_i / M_i) gamma_max,
//     phi_i = clampMaxAbs(sigma_i^-1 alpha_i v_i, gamma_i),
//   zeta = clampMaxAbs(sum_i phi_i, gamma_max),
// clampMaxAbs(w, d) = w where max_j |w_j| <= d, else d w / max_j |w_j|. Every mode's share of the
// command and the command itself are bounded by gamma_max (controller.sdls_gamma_max, rad/s or
// m/s per DOF) whatever sigma_i: bounded through singularities without a damping constant;
// away from them (gamma_i large enough) it is the pseudo-inverse. Degraded when sigma_min <
// singular_threshold.
#pragma once

#include <Eigen/SVD>

#include "core/solvers/solver.h"

namespace vmsim {

class SdlsSolver final : public VelocitySolver {
 public:
  explicit SdlsSolver(const SolverOptions& o) : options_(o) {}
  void solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) override;

 private:
  SolverOptions options_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::VectorXd rho_, phi_;  // n
};

}  // namespace vmsim
