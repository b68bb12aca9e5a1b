// Thrust allocation of an over- or under-actuated vehicle (docs/vehicles.md, "Allocation").
// B_S (k x m): the rows of the 6 x m allocation matrix B (body wrench [N; N m] per unit command
// of each of the m thrusters, vehicle frame) of the k commanded DOFs; lo <= u <= hi the
// commands' bounds (lo <= 0 <= hi: zero is always allowed); W = diag(weights) > 0. For a
// desired wrench w (k) the command solves
//   max s in [0, 1], then min 1/2 u^T W u,   s.t.  B_S u = s w,  lo <= u <= hi,
// as one convex QP in x = [u; s]: min 1/2 u^T W u - rho s, where rho is far above the
// marginal cost of s (an exact penalty: s reaches its largest feasible value; rho = 1e3 (1 +
// u_p^T W u_p + sum_j W_j max(lo_j^2, hi_j^2))). A primal
// active-set method (Nocedal & Wright, Algorithm 16.3) solves it from the feasible point
// x0 = [s0 u_p; s0], u_p = W^-1 B_S^T (B_S W^-1 B_S^T)^-1 w (the weighted pseudo-inverse) and
// s0 the largest scale that keeps s0 u_p within the bounds. Every iterate is feasible, so:
//   s = 1: the wrench is reproduced exactly, also when single thrusters saturate (the others
//          take over through B's null space);
//   s < 1: the wrench is not attainable; s w, the largest attainable multiple, is produced
//          (its direction is kept; no command is clipped on its own).
// When u_p is within the bounds (the usual case) it is the answer, with no iteration.
// Sized at construction; allocate() does not allocate memory.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

namespace vmsim {

struct AllocationResult {
  double scale = 1.0;     // s: 1 = exact, < 1 = the wrench was scaled down to s w
  int iterations = 0;     // active-set iterations (0: the pseudo-inverse fitted)
  bool at_bound = false;  // some command is at a bound of its range
};

class ThrustAllocator {
 public:
  // B_S: k x m with full row rank k <= m; lo, hi, weights: m each.
  ThrustAllocator(const Eigen::MatrixXd& B_S, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                  const Eigen::VectorXd& weights);
  int rows() const { return static_cast<int>(B_.rows()); }
  int thrusters() const { return static_cast<int>(B_.cols()); }
  // The commands u (m) for the wrench w (k).
  AllocationResult allocate(const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::Ref<Eigen::VectorXd> u);

 private:
  // One equality-constrained step from x_ with the fixed variables held: p (n), lambda (k).
  void solveStep(const Eigen::Ref<const Eigen::VectorXd>& w, double rho, bool project = false);
  // The fixed variable whose bound multiplier has the wrong sign (most), or -1.
  int releasable(const Eigen::Ref<const Eigen::VectorXd>& w, double rho) const;
  // Moves x_ along p_ as far as the bounds allow (<= 1); fixes the blocking variable. Returns
  // whether a bound blocked the step.
  bool moveAlongStep();
  // Makes the equality exact on the final active set (see the .cc).
  void polish(const Eigen::Ref<const Eigen::VectorXd>& w);

  Eigen::MatrixXd B_;                        // k x m
  Eigen::VectorXd lower_, upper_, weights_;  // n = m + 1 (the last: s in [0, 1]; weight 0)
  Eigen::MatrixXd pinv_;                     // m x k: W^-1 B^T (B W^-1 B^T)^-1
  Eigen::VectorXd x_, p_, lambda_, rhs_;
  Eigen::MatrixXd kkt_;  // (n + k) square
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::Matrix<bool, Eigen::Dynamic, 1> fixed_;
};

}  // namespace vmsim
