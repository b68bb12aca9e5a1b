// The priority scheme of a task stack (docs/task_priority.md): tasks 1..p in priority order,
// each with J_i (m_i x n) and the commanded task velocity x_i = sigma_i,d_dot + K_i e_i
// (core/tasks/task.h). N_i is the null-space projector of the augmented Jacobian
// [J_1; ...; J_i] (N_0 = I), built level by level: N_i = N_{i-1} - V_r V_r^T with V_r the
// right singular vectors of J_i N_{i-1} whose singular values exceed pinv_tolerance.
//   recursive (Siciliano & Slotine 1991): each level compensates the levels above,
//     zeta_i = zeta_{i-1} + (J_i N_{i-1})# (x_i - J_i zeta_{i-1}),  zeta_0 = 0,
//   singularity_robust (Chiaverini 1997): each level solved alone, then projected,
//     zeta_i = zeta_{i-1} + N_{i-1} J_i# x_i,
// with # the configured velocity solver (controller.method). For wdls with weights W the
// projectors are W-orthogonal, N_i = N_{i-1} - W^-1/2 V_r V_r^T W^1/2 with V_r from the SVD of
// J_i N_{i-1} W^-1/2: the weighted solution W^-1 (J_i N)^T y then still lies in the null space
// of the levels above, and a compatible stack reaches the weighted minimum norm of [J_1; ...]. A one-task stack is the
// seeds' resolved-rate law zeta = J# x, computed by the same code (level 1 has N_0 = I and is solved on J_1 itself).
// Set-based tasks: the stack is first solved without their rows; they then choose their active rows from that command,
// and the stack is solved again until no further row is needed (at most once per set-based row). The projector P_i =
// V_r V_r^T onto the row space of B = J_i N_{i-1} (or B W^-1/2) comes from a Cholesky factor of B B^T when B has full
// row rank and is well conditioned: with B B^T = L L^T, the rows of Y = L^-1 B are an orthonormal basis of that row
// space and P_i = Y^T Y (Cholesky QR: B (I - P_i) = 0 to rounding, P_i orthogonal to about eps cond(B)^2, at most
// ~2e-12 below kProjectorConditionLimit; no SVD). "Well conditioned" is the sufficient sigma_min >= max(pinv_tolerance,
// |B|_F / kProjectorConditionLimit), decided by one Cholesky test (core/solvers/singular_values.h). Otherwise (rank
// deficient, a singular value at or below pinv_tolerance, or ill conditioned) from the rank-revealing SVD of B as
// written above. Sized at construction and by reserve(); after reserve(), solve() does not allocate, also when a
// set-based task's active set changes (each row count of its level has its own buffers).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>

#include "core/choices.h"
#include "core/solvers/singular_values.h"
#include "core/solvers/solver.h"
#include "core/tasks/task.h"

namespace vmsim {

class TaskPriority {
 public:
  // Above this condition number of B the projector comes from the SVD of B.
  static constexpr double kProjectorConditionLimit = 1e2;

  TaskPriority(PriorityScheme scheme, SolverMethod method, const SolverOptions& options, int nzeta, int levels);
  // Preallocates the buffers of every row count a set-based task of `tasks` can have (a solve
  // of each size on zeros), so that solve() allocates nothing. Optional: without it the
  // buffers are sized on first use.
  void reserve(const std::vector<Task*>& tasks);
  // Solves the stack (each task already update()d) into zeta (n).
  void solve(const std::vector<Task*>& tasks, Eigen::VectorXd* zeta);

  // Level i of the last solve: the solver's result, whether it was solved on J_i N_{i-1}
  // with a projector from levels above (false: on J_i itself), and whether it took part.
  const SolveResult& levelResult(int i) const { return level(i).current().result; }
  bool levelProjected(int i) const { return level(i).projected; }
  bool levelSolved(int i) const { return level(i).solved; }
  int solvesLastTick() const { return solves_; }  // 1 + re-solves for set-based rows
  PriorityScheme scheme() const { return scheme_; }

 private:
  struct LevelRows {  // a level's solve at one row count
    std::unique_ptr<VelocitySolver> solver;
    SolveResult result;
    Eigen::MatrixXd A;         // J_i N_{i-1}
    Eigen::VectorXd x, r;      // x_i, and the residual x_i - J_i zeta_{i-1}
    Eigen::MatrixXd A_scaled;  // A W^-1/2 (wdls with weights)
    // The projector's inputs: the Cholesky test of B's conditioning, B B^T, its Cholesky
    // factor, Y = L^-1 B (m x n); the SVD
    // where those do not serve.
    SingularValues row_space_values;
    Eigen::MatrixXd gram, Y;
    Eigen::LLT<Eigen::MatrixXd> llt;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd;  // of B, rank-revealing fallback
    // A smooth set-based level's regularised inversion: C = A^1/2 B, F = G^-1 A C (m x n),
    // u (m), y (n).
    Eigen::MatrixXd C, F;
    Eigen::VectorXd u, y;
  };
  struct Level {
    // One entry for a task of fixed size; for a set-based task one per row count (index m).
    std::vector<LevelRows> rows;
    size_t used = 0;  // the entry of the last solve
    bool set_based = false;
    bool projected = false, solved = false;
    const LevelRows& current() const { return rows[used]; }
  };
  LevelRows& rowsFor(Level* l, const Task& t);
  const Level& level(int i) const { return levels_.at(static_cast<size_t>(i)); }
  void solveOnce(const std::vector<Task*>& tasks, Eigen::VectorXd* zeta);
  // N_ -= P(B) (weighted: W^-1/2 P W^1/2); N_ (I - P) where N_ is no symmetric projector.
  void subtractRowSpaceProjector(LevelRows* l, const Eigen::MatrixXd& B, bool weighted);
  // A smooth set-based level (activations a, m): y = X^{#a} r (n) into l->y, the regularised
  // inverse of docs/task_priority.md; and the null-space update N_ (I - X^{#a} X).
  void solveSmooth(LevelRows* l, const Eigen::MatrixXd& X, const Eigen::VectorXd& r, const Eigen::VectorXd& a);
  void solveSmoothFactor(LevelRows* l, const Eigen::MatrixXd& X, const Eigen::VectorXd& a);  // C, its G's factor
  void solveLevel(Level* lv, const Task& t, bool first, bool below, Eigen::VectorXd* zeta);
  void subtractSmoothProjector(LevelRows* l, const Eigen::VectorXd& a);
  // N_ times v (n), into dzeta_; v itself where N_ is a symmetric projector and v in its range.
  void projectStep(const Eigen::VectorXd& v, bool always);
  // N_ -= (N_ W^-1/2 v)(W^1/2 v)^T (W = I unweighted): N_ (I - P) one rank at a time.
  template <typename V>
  void subtractProductRankOne(const V& v, bool weighted);
  void sizeSolver(LevelRows* l, int rows);
  void sizeProjector(LevelRows* l, int rows);

  PriorityScheme scheme_;
  SolverMethod method_;
  SolverOptions options_;
  double tolerance_;
  int n_;
  std::vector<Level> levels_;
  Eigen::MatrixXd N_;  // n x n
  Eigen::MatrixXd P_;  // n x n, the weighted projector (wdls with weights)
  Eigen::VectorXd w_half_, w_half_inv_;
  Eigen::VectorXd dzeta_;           // n
  Eigen::MatrixXd Z_;               // n x n: X^{#a} X of a smooth level
  Eigen::VectorXd tmp_n_, tmp2_n_;  // n
  bool n_projector_ = true;         // N_ is a symmetric projector (no smooth level above)
  int solves_ = 0;
};

}  // namespace vmsim
