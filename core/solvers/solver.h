// The velocity-solver interface: given a task Jacobian J (m x n) and a task velocity
// x_dot (m), find quasi-velocities zeta (n) with J zeta ~= x_dot.
// Status codes follow KDL: 0 ok, positive = degraded (near a singularity), negative = failed.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/choices.h"

namespace vmsim {

enum class SolveStatus { Ok = 0, Degraded = 1, Failed = -1 };

const char* toString(SolveStatus s);

struct SolveResult {
  Eigen::VectorXd zeta;  // n; zero when the solve failed (never NaN)
  SolveStatus status = SolveStatus::Ok;
};

// Options shared by the solvers. Units follow J (m/rad per unit of zeta).
struct SolverOptions {
  double singular_threshold = 1e-3;  // sigma_min below this -> Degraded (or Failed for inverse)
  double pinv_tolerance = 1e-6;      // pinv: singular values below this are dropped
  double damping = 0.05;             // dls: lambda
  // dls: variable damping (Nakamura & Hanafusa; Chiaverini): lambda^2 = damping^2 (1 -
  // (sigma_min / damping_region)^2) where sigma_min < damping_region, else 0; 0 = fixed damping.
  double damping_region = 0;
  double transpose_gain = 1.0;       // transpose: zeta = alpha J^T x_dot
  Eigen::VectorXd weights;           // weighted dls: per-DOF weights w_i > 0 (size n), empty = 1
  double sdls_gamma_max = M_PI / 4;  // sdls: the largest |zeta_i| of a mode and of the command [rad/s | m/s]
};

class VelocitySolver {
 public:
  virtual ~VelocitySolver() = default;
  // Solves for zeta. `out` is reused between ticks (no allocation once sized).
  virtual void solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& x_dot, SolveResult* out) = 0;
};

// Creates the solver for `method` (core/choices.h).
std::unique_ptr<VelocitySolver> makeSolver(SolverMethod method, const SolverOptions& options);

}  // namespace vmsim
