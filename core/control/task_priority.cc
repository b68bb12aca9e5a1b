#include "core/control/task_priority.h"

#include <algorithm>
#include <cmath>

#include "core/expects.h"
#include "core/solvers/small_products.h"

namespace vmsim {

TaskPriority::TaskPriority(PriorityScheme scheme, SolverMethod method, const SolverOptions& options, int nzeta,
                           int levels)
    : scheme_(scheme), method_(method), options_(options), tolerance_(options.pinv_tolerance), n_(nzeta) {
  VMSIM_EXPECTS(levels >= 1, "a task stack of at least one task");
  levels_.resize(static_cast<size_t>(levels));
  for (Level& l : levels_) {
    l.rows.resize(1);
    l.rows[0].solver = makeSolver(method, options);
  }
  N_.setIdentity(n_, n_);
  dzeta_.setZero(n_);
  if (method == SolverMethod::Wdls && options.weights.size() != 0) {
    VMSIM_EXPECTS(options.weights.size() == n_, "wdls: one weight per DOF of zeta");
    w_half_ = options.weights.cwiseSqrt();
    w_half_inv_ = w_half_.cwiseInverse();
    P_.setZero(n_, n_);
  }
}

TaskPriority::LevelRows& TaskPriority::rowsFor(Level* l, const Task& t) {
  l->used = l->set_based ? static_cast<size_t>(t.dimension()) : 0;
  while (l->rows.size() <= l->used) {  // only without reserve()
    l->rows.emplace_back();
    l->rows.back().solver = makeSolver(method_, options_);
  }
  return l->rows[l->used];
}

void TaskPriority::reserve(const std::vector<Task*>& tasks) {
  VMSIM_EXPECTS(tasks.size() == levels_.size(), "the stack it was sized for");
  for (size_t i = 0; i < levels_.size(); ++i) {
    Level& l = levels_[i];
    l.set_based = tasks[i]->setBased();
    if (!l.set_based) {
      // A level below a set-based one is solved on J_i N_{i-1} only once that task has rows:
      // size its projected buffers now.
      const int rows = tasks[i]->maxDimension();
      LevelRows& b = l.rows[0];
      if (i > 0 && b.A.rows() != rows) {
        b.A.setZero(rows, n_);
        b.r.setZero(rows);
        if (w_half_.size() != 0) b.A_scaled.setZero(rows, n_);
      }
      if (rows > 0) sizeSolver(&b, rows);
      sizeProjector(&b, rows);
      continue;
    }
    const int max_rows = tasks[i]->maxDimension();
    while (static_cast<int>(l.rows.size()) <= max_rows) {
      l.rows.emplace_back();
      l.rows.back().solver = makeSolver(method_, options_);
    }
    for (int m = 1; m <= max_rows; ++m) {  // a solve and a projector of each size, on zeros
      LevelRows& b = l.rows[static_cast<size_t>(m)];
      b.A.setZero(m, n_);
      b.x.setZero(m);
      b.r.setZero(m);
      sizeSolver(&b, m);
      b.A.setZero();
      if (w_half_.size() != 0) b.A_scaled.setZero(m, n_);
      sizeProjector(&b, m);
    }
  }
}

void TaskPriority::sizeSolver(LevelRows* l, int rows) {
  // On zeros both of a solver's status paths run (the certificate fails on J = 0, the values
  // follow), so whichever a tick takes finds its buffers sized.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, n_);
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(rows);
  l->solver->solve(a, x, &l->result);
  if (rows == n_) {  // square: so that the inverse solver sizes its LU too
    a.setIdentity();
    l->solver->solve(a, x, &l->result);
  }
}

void TaskPriority::sizeProjector(LevelRows* l, int rows) {
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(rows, n_);
  l->gram.setZero(rows, rows);
  l->row_space_values.certainlyAtLeastFromGram(l->gram, 1.0);  // sizes the test's buffers
  l->Y.setZero(rows, n_);
  l->llt.compute(Eigen::MatrixXd::Identity(rows, rows));  // sizes the factor (LLT(rows) leaves its info unset)
  l->svd.compute(zero, Eigen::ComputeThinV);
}

void TaskPriority::subtractRowSpaceProjector(LevelRows* l, const Eigen::MatrixXd& B, bool weighted) {
  const Eigen::Index m = B.rows();
  // Full row rank (every singular value above pinv_tolerance, as the SVD path would keep them
  // all) and well conditioned: P = Y^T Y with Y = L^-1 B, L L^T = B B^T, decided by the
  // Cholesky test of the sufficient sigma_min >= max(tol, |B|_F / 1e2) (sigma_max <= |B|_F):
  // no eigenproblem.
  bool cholesky = false;
  if (m > 0 && m <= B.cols()) {
    gramOfRows(B, &l->gram);                              // B B^T, for the test and the factor
    const double frobenius = std::sqrt(l->gram.trace());  // |B|_F
    cholesky = l->row_space_values.certainlyAtLeastFromGram(l->gram,
                                                            std::max(tolerance_, frobenius / kProjectorConditionLimit));
  }
  if (cholesky) {
    l->llt.compute(l->gram);
    if (l->llt.info() == Eigen::Success) {
      l->Y = B;
      forwardSubstitute(l->llt.matrixLLT(), &l->Y);  // its lower triangle is L
      if (weighted) {
        P_.noalias() = l->Y.transpose().lazyProduct(l->Y);
        N_.noalias() -= w_half_inv_.asDiagonal() * P_ * w_half_.asDiagonal();
      } else {
        subtractGramOfColumns(l->Y, &N_);  // N stays symmetric (unweighted)
      }
      return;
    }
  }
  // N_i = N_{i-1} - V_r V_r^T (row space of B, singular values above pinv_tolerance)
  l->svd.compute(B, Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = l->svd.singularValues();
  for (Eigen::Index c = 0; c < sv.size(); ++c) {
    if (!(sv[c] > tolerance_)) continue;
    const auto v = l->svd.matrixV().col(c);
    if (weighted)
      N_.noalias() -= w_half_inv_.cwiseProduct(v) * w_half_.cwiseProduct(v).transpose();
    else
      N_.noalias() -= v * v.transpose();
  }
}

void TaskPriority::solveOnce(const std::vector<Task*>& tasks, Eigen::VectorXd* zeta) {
  ++solves_;
  bool first = true;  // no level solved yet: zeta = 0, N = I
  for (size_t i = 0; i < levels_.size(); ++i) {
    Level& lv = levels_[i];
    const Task& t = *tasks[i];
    lv.set_based = t.setBased();
    lv.solved = t.dimension() > 0;
    lv.projected = !first;
    if (!lv.solved) continue;
    LevelRows& l = rowsFor(&lv, t);
    bool below = false;  // a level below: this one's projector is needed
    for (size_t k = i + 1; k < levels_.size(); ++k) below = below || tasks[k]->maxDimension() > 0;
    const bool weighted = w_half_.size() != 0;
    t.commandedVelocity(&l.x);
    const Eigen::MatrixXd& J = t.jacobian();
    if (!first) multiplyRowsBy(J, N_, &l.A);
    const Eigen::MatrixXd& A = first ? J : l.A;  // J_i N_{i-1}
    if (scheme_ == PriorityScheme::Recursive) {
      // zeta_i = zeta_{i-1} + (J_i N_{i-1})# (x_i - J_i zeta_{i-1})
      if (first) {
        l.solver->solve(J, l.x, &l.result);
      } else {
        l.r = l.x;
        l.r.noalias() -= J * *zeta;
        l.solver->solve(A, l.r, &l.result);
      }
      dzeta_ = l.result.zeta;
    } else {
      // zeta_i = zeta_{i-1} + N_{i-1} J_i# x_i
      l.solver->solve(J, l.x, &l.result);
      if (first)
        dzeta_ = l.result.zeta;
      else
        dzeta_.noalias() = N_ * l.result.zeta;
    }
    if (first)
      *zeta = dzeta_;
    else
      *zeta += dzeta_;
    // N_i = N_{i-1} - V_r V_r^T (row space of J_i N_{i-1}); not needed after the last level
    if (below) {
      if (weighted) l.A_scaled.noalias() = A * w_half_inv_.asDiagonal();
      if (first) {  // N_0 = I (n x n, sized at construction)
        N_.setZero();
        N_.diagonal().setOnes();
      }
      subtractRowSpaceProjector(&l, weighted ? l.A_scaled : A, weighted);
    }
    first = false;
  }
  if (first) zeta->setZero(n_);
}

void TaskPriority::solve(const std::vector<Task*>& tasks, Eigen::VectorXd* zeta) {
  VMSIM_EXPECTS(tasks.size() == levels_.size(), "the stack it was sized for");
  solves_ = 0;
  bool set_based = false;
  for (Task* t : tasks) {
    if (t->setBased()) {
      t->deactivateAll();
      set_based = true;
    }
  }
  solveOnce(tasks, zeta);  // the command without set-based rows
  if (!set_based) return;
  bool changed = false;
  for (Task* t : tasks)
    if (t->setBased()) changed = t->activate(*zeta) || changed;
  int max_rounds = 0;
  for (Task* t : tasks)
    if (t->setBased()) max_rounds += t->maxDimension();
  for (int round = 0; changed && round < max_rounds; ++round) {
    solveOnce(tasks, zeta);
    changed = false;
    for (Task* t : tasks)
      if (t->setBased()) changed = t->grow(*zeta) || changed;
  }
}

}  // namespace vmsim
