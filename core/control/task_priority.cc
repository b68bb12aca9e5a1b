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
  tmp_n_.setZero(n_);
  tmp2_n_.setZero(n_);
  Z_.setZero(n_, n_);
  if (method == SolverMethod::Wdls && options.weights.size() != 0) {
    VMSIM_EXPECTS(options.weights.size() == n_, "wdls: one weight per DOF of zeta");
    w_half_ = options.weights.cwiseSqrt();
    w_half_inv_ = w_half_.cwiseInverse();
  }
  P_.setZero(n_, n_);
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
      b.C.setZero(m, n_);  // the smooth inversion's buffers
      b.F.setZero(m, n_);
      b.u.setZero(m);
      b.y.setZero(n_);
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

template <typename V>
void TaskPriority::subtractProductRankOne(const V& v, bool weighted) {
  // N -= (N W^-1/2 v)(W^1/2 v)^T
  if (weighted) {
    tmp_n_ = w_half_inv_.cwiseProduct(v);
    tmp2_n_.noalias() = N_ * tmp_n_;
    tmp_n_ = w_half_.cwiseProduct(v);
  } else {
    tmp_n_ = v;
    tmp2_n_.noalias() = N_ * tmp_n_;
  }
  N_.noalias() -= tmp2_n_ * tmp_n_.transpose();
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
      if (!n_projector_) {                           // N (I - P), P = sum_r W^-1/2 y_r y_r^T W^1/2 over Y's rows y_r^T
        for (Eigen::Index r = 0; r < m; ++r) subtractProductRankOne(l->Y.row(r).transpose(), weighted);
      } else if (weighted) {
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
    if (!n_projector_) {  // N (I - W^-1/2 v v^T W^1/2)
      subtractProductRankOne(v, weighted);
    } else if (weighted) {
      N_.noalias() -= w_half_inv_.cwiseProduct(v) * w_half_.cwiseProduct(v).transpose();
    } else {
      N_.noalias() -= v * v.transpose();
    }
  }
}

void TaskPriority::solveSmoothFactor(LevelRows* l, const Eigen::MatrixXd& X, const Eigen::VectorXd& a) {
  // C = A^1/2 X and the Cholesky factor of G = C C^T + lambda^2 I (lambda: controller.damping)
  l->C = a.cwiseSqrt().asDiagonal() * X;
  gramOfRows(l->C, &l->gram);
  l->gram.diagonal().array() += options_.damping * options_.damping;
  l->llt.compute(l->gram);
}

void TaskPriority::solveSmooth(LevelRows* l, const Eigen::MatrixXd& X, const Eigen::VectorXd& r,
                               const Eigen::VectorXd& a) {
  // X^{#a} = (X^T A X + lambda^2 I)^-1 X^T A^2 = C^T (C C^T + lambda^2 I)^-1 A^3/2, C = A^1/2 X
  solveSmoothFactor(l, X, a);
  l->u = a.array().pow(1.5).matrix().cwiseProduct(r);
  l->llt.solveInPlace(l->u);
  l->y.noalias() = l->C.transpose() * l->u;
  const bool ok = l->llt.info() == Eigen::Success && l->y.allFinite();
  if (!ok) l->y.setZero(X.cols());
  l->result.zeta = l->y;
  l->result.status = ok ? SolveStatus::Ok : SolveStatus::Failed;
}

void TaskPriority::subtractSmoothProjector(LevelRows* l, const Eigen::VectorXd& a) {
  // Z = X^{#a} X = C^T G^-1 A C (the factor of G from solveSmooth); N <- N (I - Z)
  l->F = a.asDiagonal() * l->C;
  l->llt.solveInPlace(l->F);
  Z_.noalias() = l->C.transpose() * l->F;
  const bool weighted = w_half_.size() != 0;
  if (weighted) Z_ = w_half_inv_.asDiagonal() * Z_ * w_half_.asDiagonal();  // back from W^1/2 coordinates
  if (n_projector_) {
    N_ -= Z_;  // Z's columns lie in N's range: N Z = Z
  } else {
    P_.noalias() = N_ * Z_;
    N_ -= P_;
  }
  n_projector_ = false;
}

void TaskPriority::projectStep(const Eigen::VectorXd& v, bool always) {
  if (always || !n_projector_) {
    dzeta_.noalias() = N_ * v;
  } else {
    dzeta_ = v;
  }
}

void TaskPriority::solveOnce(const std::vector<Task*>& tasks, Eigen::VectorXd* zeta) {
  ++solves_;
  n_projector_ = true;
  bool first = true;  // no level solved yet: zeta = 0, N = I
  for (size_t i = 0; i < levels_.size(); ++i) {
    Level& lv = levels_[i];
    const Task& t = *tasks[i];
    lv.set_based = t.setBased();
    lv.solved = t.dimension() > 0;
    lv.projected = !first;
    if (!lv.solved) continue;
    bool below = false;  // a level below: this one's projector is needed
    for (size_t k = i + 1; k < levels_.size(); ++k) below = below || tasks[k]->maxDimension() > 0;
    solveLevel(&lv, t, first, below, zeta);
    first = false;
  }
  if (first) zeta->setZero(n_);
}

void TaskPriority::solveLevel(Level* lv, const Task& t, bool first, bool below, Eigen::VectorXd* zeta) {
  LevelRows& l = rowsFor(lv, t);
  const bool weighted = w_half_.size() != 0;
  const Eigen::VectorXd* activation = t.activation();  // a smooth set-based level
  t.commandedVelocity(&l.x);
  const Eigen::MatrixXd& J = t.jacobian();
  if (!first) multiplyRowsBy(J, N_, &l.A);
  const Eigen::MatrixXd& A = first ? J : l.A;  // J_i N_{i-1}
  const bool recursive = scheme_ == PriorityScheme::Recursive;
  // recursive: zeta_i = zeta_{i-1} + N_{i-1} (J_i N_{i-1})# (x_i - J_i zeta_{i-1});
  // singularity_robust: zeta_i = zeta_{i-1} + N_{i-1} J_i# x_i. N_{i-1} times a vector of its
  // range is the vector itself while N is a symmetric projector.
  if (recursive && !first) {
    l.r = l.x;
    l.r.noalias() -= J * *zeta;
  }
  const Eigen::MatrixXd& X = recursive ? A : J;
  const Eigen::VectorXd& r = recursive && !first ? l.r : l.x;
  if (activation) {
    if (weighted) l.A_scaled.noalias() = X * w_half_inv_.asDiagonal();
    solveSmooth(&l, weighted ? l.A_scaled : X, r, *activation);
    if (weighted) l.y = w_half_inv_.cwiseProduct(l.y);
    projectStep(l.y, !recursive && !first);
  } else {
    l.solver->solve(X, r, &l.result);
    if (first)
      dzeta_ = l.result.zeta;
    else
      projectStep(l.result.zeta, !recursive);
  }
  if (first)
    *zeta = dzeta_;
  else
    *zeta += dzeta_;
  if (!below) return;  // N_i is not needed after the last level
  if (first) {         // N_0 = I (n x n, sized at construction)
    N_.setZero();
    N_.diagonal().setOnes();
  }
  if (activation) {
    if (!recursive && !first) {  // singularity_robust solved J_i: the projector is of J_i N_{i-1}
      if (weighted) l.A_scaled.noalias() = A * w_half_inv_.asDiagonal();
      solveSmoothFactor(&l, weighted ? l.A_scaled : A, *activation);
    }
    subtractSmoothProjector(&l, *activation);
    return;
  }
  if (weighted) l.A_scaled.noalias() = A * w_half_inv_.asDiagonal();
  subtractRowSpaceProjector(&l, weighted ? l.A_scaled : A, weighted);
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
