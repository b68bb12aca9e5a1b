// The priority schemes against independent computations: the one-level stack is the solver
// itself (bit for bit), lower levels lie in the null space of the levels above, a conflicting
// level reaches the least-squares optimum of its projected problem (Eigen's own null-space
// basis and least squares), singularity_robust stays bounded through an algorithmic
// singularity where recursive pinv peaks; and in closed loop on the 7-DOF DH arm (kinematic
// integration q += q_dot dt is exact for hinges): the null-space property at every tick, an
// ee error trajectory that changes only at second order, and the joint-range guarantee with
// and without avoidance on random targets.
#include "core/control/task_priority.h"

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/control/joint_limit_guard.h"
#include "core/tasks/ee_task.h"
#include "core/tasks/joint_limits_task.h"
#include "core/tasks/posture_task.h"
#include "tests/core/tasks/task_test_support.h"

namespace vmsim {
namespace {

// A task with a fixed Jacobian and commanded velocity (x = K e with K = 1, e = x).
class LinearTask final : public Task {
 public:
  LinearTask(const Eigen::MatrixXd& J, const Eigen::VectorXd& x)
      : Task("linear", static_cast<int>(J.rows()), static_cast<int>(J.cols()), Eigen::VectorXd::Ones(1)) {
    set(J, x);
  }
  void set(const Eigen::MatrixXd& J, const Eigen::VectorXd& x) {
    jacobian_ = J;
    error_ = x;
  }
  void update(const TaskInputs&) override {}
};

// A set-based task with smooth activation and fixed rows: weights a in (0, 1] per row.
class WeightedTask final : public Task {
 public:
  WeightedTask(const Eigen::MatrixXd& J, const Eigen::VectorXd& x, const Eigen::VectorXd& a)
      : Task("weighted", static_cast<int>(J.rows()), static_cast<int>(J.cols()), Eigen::VectorXd::Ones(1)), a_(a) {
    jacobian_ = J;
    error_ = x;
  }
  void update(const TaskInputs&) override {}
  bool setBased() const override { return true; }
  bool smooth() const override { return true; }
  const Eigen::VectorXd* activation() const override { return &a_; }

 private:
  Eigen::VectorXd a_;
};

Eigen::MatrixXd gaussianMatrix(int m, int n, unsigned seed) {
  std::mt19937 rng(seed);
  return test::gaussianVector(&rng, m * n).reshaped(m, n);
}

Eigen::VectorXd solveStack(PriorityScheme scheme, SolverMethod method, std::vector<Task*> tasks, int n,
                           SolverOptions o = {}) {
  TaskPriority p(scheme, method, o, n, static_cast<int>(tasks.size()));
  Eigen::VectorXd zeta;
  p.solve(tasks, &zeta);
  return zeta;
}

TEST(TaskPriority, OneLevelStackIsTheSolverBitForBit) {
  for (const auto& [method, name] : ChoiceTable<SolverMethod>::names) {
    for (PriorityScheme scheme : {PriorityScheme::Recursive, PriorityScheme::SingularityRobust}) {
      const int m = method == SolverMethod::Inverse ? 6 : 3;
      const Eigen::MatrixXd J = gaussianMatrix(m, 6, 4);
      const Eigen::VectorXd x = gaussianMatrix(m, 1, 5);
      SolverOptions o;
      o.weights = Eigen::VectorXd::LinSpaced(6, 1, 3);
      SolveResult direct;
      makeSolver(method, o)->solve(J, x, &direct);
      LinearTask t(J, x);
      EXPECT_EQ(solveStack(scheme, method, {&t}, 6, o), direct.zeta) << name;
    }
  }
}

TEST(TaskPriority, RecursivePinvKeepsEachLevelInTheNullSpaceOfTheLevelsAbove) {
  const Eigen::MatrixXd J1 = gaussianMatrix(3, 9, 1), J2 = gaussianMatrix(2, 9, 2), J3 = gaussianMatrix(9, 9, 3);
  const Eigen::VectorXd x1 = gaussianMatrix(3, 1, 4), x2 = gaussianMatrix(2, 1, 5), x3 = gaussianMatrix(9, 1, 6);
  LinearTask t1(J1, x1), t2(J2, x2), t3(J3, x3);
  const Eigen::VectorXd z1 = solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&t1}, 9);
  const Eigen::VectorXd z12 = solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&t1, &t2}, 9);
  const Eigen::VectorXd z123 = solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&t1, &t2, &t3}, 9);
  EXPECT_LT((J1 * z123 - x1).norm(), 1e-12);  // full rank: level 1 exact
  EXPECT_LT((J2 * z123 - x2).norm(), 1e-12);  // 3 + 2 <= 9: level 2 exact too
  EXPECT_LT((J1 * (z12 - z1)).norm(), 1e-12);
  EXPECT_LT((J1 * (z123 - z12)).norm(), 1e-12);
  EXPECT_LT((J2 * (z123 - z12)).norm(), 1e-12);
}

// The projector of a level is the orthogonal projector onto the row space of its Jacobian on
// each of its paths: the Cholesky factor of J J^T (condition 3), the SVD (condition 3e5, above
// kProjectorConditionLimit; and rank 2). With a posture level J2 = I below, the recursive pinv
// stack gives zeta = z1 + N1 (x2 - z1), N1 = I - J1^+ J1 from Eigen's complete orthogonal
// decomposition (independent of both paths). Measured: 5e-16, 2.3e-11 (the level-1 solve's own
// eps cond) and 4e-16 relative.
TEST(TaskPriority, TheNullSpaceProjectorIsOrthogonalOnTheCholeskyAndTheSvdPath) {
  const Eigen::MatrixXd base = gaussianMatrix(3, 7, 21);
  Eigen::MatrixXd ill = base;
  ill.row(2) = base.row(1) + 1e-5 * base.row(2);  // full rank, condition ~3e5
  Eigen::MatrixXd deficient = base;
  deficient.row(2) = 2.0 * base.row(0) - base.row(1);  // rank 2
  const Eigen::VectorXd x2 = gaussianMatrix(7, 1, 23);
  for (const Eigen::MatrixXd& J1 : {base, ill, deficient}) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J1);
    const Eigen::VectorXd s = svd.singularValues();
    const Eigen::VectorXd x1 = J1 * gaussianMatrix(7, 1, 22);  // consistent, also for rank 2
    LinearTask t1(J1, x1), t2(Eigen::MatrixXd::Identity(7, 7), x2);
    const Eigen::VectorXd zeta = solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&t1, &t2}, 7);
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J1);
    const Eigen::VectorXd z1 = cod.solve(x1);
    const Eigen::MatrixXd N1 = Eigen::MatrixXd::Identity(7, 7) - cod.pseudoInverse() * J1;
    const Eigen::VectorXd expected = z1 + N1 * (x2 - z1);
    EXPECT_LT((zeta - expected).norm(), 1e-9 * expected.norm())
        << "condition " << s[0] / s[2] << ", singular values " << s.transpose();
    EXPECT_LT((J1 * (zeta - z1)).norm(), 1e-9 * expected.norm());  // level 2 moves in null(J1)
  }
}

// A level's status is that of the exact SVD of what it solves: a projected level J2 N1 well
// away from its singularity is Ok; with J2's last row nearly in J1's row space its sigma_min
// falls below singular_threshold and it reports Degraded.
TEST(TaskPriority, ALevelIsDegradedExactlyWhereItsProjectedSigmaMinIsBelowTheThreshold) {
  const Eigen::MatrixXd J1 = gaussianMatrix(4, 11, 31);
  const Eigen::MatrixXd J2 = gaussianMatrix(5, 11, 32);
  LinearTask t1(J1, gaussianMatrix(4, 1, 33)), t2(J2, gaussianMatrix(5, 1, 34));
  SolverOptions o;
  o.damping = 0.01;
  TaskPriority p(PriorityScheme::Recursive, SolverMethod::Dls, o, 11, 2);
  p.reserve({&t1, &t2});
  Eigen::VectorXd zeta;
  p.solve({&t1, &t2}, &zeta);
  EXPECT_EQ(p.levelResult(0).status, SolveStatus::Ok);
  EXPECT_EQ(p.levelResult(1).status, SolveStatus::Ok);
  Eigen::MatrixXd near = J2;
  near.row(4) = J1.row(0) + 1e-5 * J2.row(4);
  t2.set(near, gaussianMatrix(5, 1, 34));
  p.solve({&t1, &t2}, &zeta);
  Eigen::MatrixXd N1 = Eigen::MatrixXd::Identity(11, 11) -
                       Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J1).pseudoInverse() * J1;
  const double exact_min = Eigen::JacobiSVD<Eigen::MatrixXd>(near * N1).singularValues().minCoeff();
  ASSERT_LT(exact_min, o.singular_threshold);
  EXPECT_EQ(p.levelResult(1).status, SolveStatus::Degraded);
}

TEST(TaskPriority, WithDlsTheCertifiedLevelsProjectorKeepsTheLevelBelowInItsNullSpace) {
  const Eigen::MatrixXd base = gaussianMatrix(3, 7, 21);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(base, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::MatrixXd cond60 =
      svd.matrixU() * Eigen::Vector3d(3.0, 2.9, 0.05).asDiagonal() * svd.matrixV().transpose();
  // sigma_min 3e-3 > singular_threshold (certified Ok, no values) at condition 1e4: the
  // projector must not take Cholesky QR (orthogonal only to ~eps 1e8) here
  const Eigen::MatrixXd certified_ill =
      svd.matrixU() * Eigen::Vector3d(30.0, 29.0, 0.003).asDiagonal() * svd.matrixV().transpose();
  Eigen::MatrixXd ill = base;
  ill.row(2) = base.row(1) + 1e-5 * base.row(2);
  Eigen::MatrixXd deficient = base;
  deficient.row(2) = 2.0 * base.row(0) - base.row(1);
  const Eigen::VectorXd x2 = gaussianMatrix(7, 1, 23);
  SolverOptions o;
  o.damping = 0.01;
  for (const Eigen::MatrixXd& J1 : {base, cond60, certified_ill, ill, deficient}) {
    const Eigen::VectorXd x1 = J1 * gaussianMatrix(7, 1, 22);
    LinearTask t1(J1, x1), t2(Eigen::MatrixXd::Identity(7, 7), x2);
    const Eigen::VectorXd z1 = solveStack(PriorityScheme::Recursive, SolverMethod::Dls, {&t1}, 7, o);
    const Eigen::VectorXd zeta = solveStack(PriorityScheme::Recursive, SolverMethod::Dls, {&t1, &t2}, 7, o);
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(J1).singularValues();
    EXPECT_GT((zeta - z1).norm(), 0.1) << "the level below moved: singular values " << s.transpose();
    EXPECT_LT((J1 * (zeta - z1)).norm(), 1e-10 * (zeta - z1).norm()) << "singular values " << s.transpose();
    // Level 2 (J2 = I) solves dls on A = N1: N1 (N1 + lambda^2 I)^-1 r = N1 r / (1 + lambda^2)
    // for the orthogonal projector N1 (here from Eigen's COD). This checks the projector, not
    // which path made it: forcing Cholesky QR on every case still meets it (errors 1e-12 to
    // 2e-10, measured), as B (I - Y^T Y) = 0 holds to rounding at any condition.
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J1);
    const Eigen::MatrixXd N1 = Eigen::MatrixXd::Identity(7, 7) - cod.pseudoInverse() * J1;
    const Eigen::VectorXd expected = z1 + N1 * (x2 - z1) / (1 + o.damping * o.damping);
    EXPECT_LT((zeta - expected).norm(), 1e-9 * (zeta - z1).norm()) << "singular values " << s.transpose();
  }
}

// Independent: an orthonormal basis Z of null(J1) from Eigen's LU kernel and QR; the level-2
// optimum is zeta1 + Z y*, y* the minimum-norm least-squares solution of (J2 Z) y = x2 - J2 zeta1.
TEST(TaskPriority, ConflictingLevelReachesTheLeastSquaresOptimumOfItsProjectedProblem) {
  const Eigen::MatrixXd J1 = gaussianMatrix(3, 7, 11);
  const Eigen::MatrixXd J2 = Eigen::MatrixXd::Identity(7, 7);  // a posture: 7 rows, conflicts with J1
  const Eigen::VectorXd x1 = gaussianMatrix(3, 1, 12), x2 = gaussianMatrix(7, 1, 13);
  LinearTask t1(J1, x1), t2(J2, x2);
  const Eigen::VectorXd zeta = solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&t1, &t2}, 7);

  const Eigen::VectorXd z1 = J1.completeOrthogonalDecomposition().solve(x1);
  const Eigen::MatrixXd K = Eigen::FullPivLU<Eigen::MatrixXd>(J1).kernel();
  const Eigen::MatrixXd Z =
      Eigen::HouseholderQR<Eigen::MatrixXd>(K).householderQ() * Eigen::MatrixXd::Identity(7, K.cols());
  const Eigen::VectorXd y = (J2 * Z).completeOrthogonalDecomposition().solve(x2 - J2 * z1);
  const Eigen::VectorXd optimum = z1 + Z * y;
  EXPECT_LT((zeta - optimum).norm(), 1e-10);
  EXPECT_LT((J1 * zeta - x1).norm(), 1e-12);  // the primary is kept
  EXPECT_GT((J2 * zeta - x2).norm(), 0.1);    // the secondary cannot be met ...
  // ... and no motion in the null space of J1 does better on it
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd other = zeta + Z * test::gaussianVector(&rng, Z.cols()) * 0.1;
    EXPECT_GT((J2 * other - x2).norm(), (J2 * zeta - x2).norm());
  }
}

// wdls with weights W: the lower level must not disturb the upper one (|J1 dzeta| ~ 0), and a
// compatible two-level stack with negligible damping reaches the weighted minimum-norm
// solution of the stacked system, W^-1 J^T (J W^-1 J^T)^-1 x with J = [J1; J2] (independent).
TEST(TaskPriority, WeightedLevelsStayInTheNullSpaceAndReachTheWeightedMinimumNorm) {
  const Eigen::MatrixXd J1 = gaussianMatrix(3, 8, 21), J2 = gaussianMatrix(2, 8, 22);
  const Eigen::VectorXd x1 = gaussianMatrix(3, 1, 23), x2 = gaussianMatrix(2, 1, 24);
  SolverOptions o;
  o.weights = (Eigen::VectorXd(8) << 1, 10, 100, 0.5, 3, 30, 2, 7).finished();
  o.damping = 1e-7;
  for (PriorityScheme scheme : {PriorityScheme::Recursive, PriorityScheme::SingularityRobust}) {
    LinearTask t1(J1, x1), t2(J2, x2);
    const Eigen::VectorXd z1 = solveStack(scheme, SolverMethod::Wdls, {&t1}, 8, o);
    const Eigen::VectorXd z12 = solveStack(scheme, SolverMethod::Wdls, {&t1, &t2}, 8, o);
    EXPECT_LT((J1 * (z12 - z1)).norm(), 1e-9) << toString(scheme);  // level 2 in null(J1)
    EXPECT_LT((J1 * z12 - x1).norm(), 1e-9) << toString(scheme);
  }
  LinearTask t1(J1, x1), t2(J2, x2);
  const Eigen::VectorXd zeta = solveStack(PriorityScheme::Recursive, SolverMethod::Wdls, {&t1, &t2}, 8, o);
  Eigen::MatrixXd J(5, 8);
  J << J1, J2;
  Eigen::VectorXd x(5);
  x << x1, x2;
  const Eigen::MatrixXd Winv = o.weights.cwiseInverse().asDiagonal();
  const Eigen::VectorXd optimum = Winv * J.transpose() * (J * Winv * J.transpose()).ldlt().solve(x);
  EXPECT_LT((zeta - optimum).norm(), 1e-8) << zeta.transpose() << "\n" << optimum.transpose();
}

TEST(TaskPriority, SingularityRobustEqualsRecursiveWhenTheLevelsAreOrthogonal) {
  Eigen::MatrixXd J1 = Eigen::MatrixXd::Zero(2, 6), J2 = Eigen::MatrixXd::Zero(3, 6);
  J1.leftCols(2) = gaussianMatrix(2, 2, 1);
  J2.rightCols(4) = gaussianMatrix(3, 4, 2);  // J2 J1^T = 0
  LinearTask t1(J1, gaussianMatrix(2, 1, 3)), t2(J2, gaussianMatrix(3, 1, 4));
  EXPECT_LT((solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&t1, &t2}, 6) -
             solveStack(PriorityScheme::SingularityRobust, SolverMethod::Pinv, {&t1, &t2}, 6))
                .norm(),
            1e-12);
}

// An algorithmic singularity: J2 = [1, delta, 0] becomes dependent on J1 = [1, 0, 0] as
// delta -> 0 (each has full rank). Recursive: (J2 N1)# = [0, 1/delta, 0]^T peaks;
// singularity_robust: |N1 J2# x2| <= |x2| / |J2|.
TEST(TaskPriority, SingularityRobustStaysBoundedThroughAnAlgorithmicSingularityWhereRecursivePeaks) {
  double peak_recursive = 0, peak_robust = 0;
  Eigen::MatrixXd J1(1, 3), J2(1, 3);
  J1 << 1, 0, 0;
  for (int k = -100; k <= 100; ++k) {
    const double delta = 0.01 * k + 0.0005;  // passes zero between two samples
    J2 << 1, delta, 0;
    LinearTask t1(J1, Eigen::VectorXd::Constant(1, 0.5)), t2(J2, Eigen::VectorXd::Constant(1, -0.5));
    peak_recursive =
        std::max(peak_recursive, solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&t1, &t2}, 3).norm());
    peak_robust =
        std::max(peak_robust, solveStack(PriorityScheme::SingularityRobust, SolverMethod::Pinv, {&t1, &t2}, 3).norm());
  }
  std::printf("[ figures ] algorithmic singularity: peak |zeta| recursive pinv %.4g, singularity_robust %.4g\n",
              peak_recursive, peak_robust);
  EXPECT_GT(peak_recursive, 1000.0);  // ~ |x2 - J2 zeta1| / delta_min = 1 / 0.0005
  EXPECT_LT(peak_robust, 1.0);        // <= |x1| + |x2|
}

// ---- closed loop on the 7-DOF DH arm ----------------------------------------------------

struct Arm7 {
  std::vector<DhRow> rows = test::arm7Rows();
  DhChain chain{rows};
  JointRanges ranges = test::rangesOf(rows);
};

struct LoopResult {
  std::vector<double> pos_err;   // per tick
  double max_null_residual = 0;  // max |J_ee (zeta - zeta_ee alone)| (ee level on top)
  double min_margin = 1e9;       // closest approach to a range end
  int guard_ticks = 0;
  double final_err = 0;
};

struct LoopSpec {
  bool posture = false, avoidance = false, guard = false;
  Eigen::VectorXd q_posture;
  TargetSpec target;
  SolverMethod method = SolverMethod::Pinv;
  double dt = 0.01, duration = 2.0;
};

LoopResult runArm7(const Arm7& arm, Eigen::VectorXd q, const LoopSpec& s) {
  const TaskModel model = test::armModel(arm.chain, q);
  EeTaskSettings es;
  es.space = TaskSpace::Position;
  EeTask ee(es, 7);
  PostureTask posture(model, s.q_posture.size() ? s.q_posture : q, Eigen::VectorXd::Constant(1, 1.0));
  JointLimitsTask limits(model, arm.ranges, 0.1, Eigen::VectorXd::Constant(1, 2.0));
  std::vector<Task*> stack;
  if (s.avoidance) stack.push_back(&limits);
  stack.push_back(&ee);
  if (s.posture) stack.push_back(&posture);
  TaskPriority priority(PriorityScheme::Recursive, s.method, {}, 7, static_cast<int>(stack.size()));
  TaskPriority alone(PriorityScheme::Recursive, s.method, {}, 7, 1);
  const JointLimitGuard guard(arm.ranges, 0);
  const Target target(s.target);
  LoopResult r;
  Matrix6Xd J;
  Eigen::VectorXd qs, zeta, zeta_ee;
  const long ticks = std::lround(s.duration / s.dt);
  for (long k = 0; k <= ticks; ++k) {
    const TaskInputs in = test::armInputs(arm.chain, q, target.at(static_cast<double>(k) * s.dt), &J, &qs);
    for (Task* t : stack) t->update(in);
    priority.solve(stack, &zeta);
    if (!s.avoidance) {
      alone.solve({&ee}, &zeta_ee);
      r.max_null_residual = std::max(r.max_null_residual, (ee.jacobian() * (zeta - zeta_ee)).norm());
    }
    if (s.guard && guard.apply(q, s.dt, &zeta)) ++r.guard_ticks;
    r.pos_err.push_back(ee.positionError());
    r.min_margin = std::min(r.min_margin, arm.ranges.margin(q));
    if (k < ticks) q += zeta * s.dt;
  }
  r.final_err = r.pos_err.back();
  return r;
}

TEST(TaskPriorityClosedLoop, LowerLevelsNeverMoveTheEeAndChangeItsErrorOnlyAtSecondOrder) {
  const Arm7 arm;
  Eigen::VectorXd q0(7);
  q0 << 0.2, 0.6, -0.3, -1.2, 0.4, 0.8, 0.1;
  LoopSpec s;
  s.target.path = TargetPath::Circle;
  const Eigen::Vector3d p0 = arm.chain.forward(q0).translation();
  s.target.point = p0 + Eigen::Vector3d(0.05, 0.0, 0.0);
  s.target.radius = 0.1;
  s.target.period = 2.0;
  s.q_posture = q0 + Eigen::VectorXd::Constant(7, 0.5);  // pulls against the ee's minimum-norm motion
  double deviation[2];
  for (int i = 0; i < 2; ++i) {
    s.dt = i == 0 ? 0.01 : 0.005;
    s.posture = false;
    const LoopResult single = runArm7(arm, q0, s);
    s.posture = true;
    const LoopResult stacked = runArm7(arm, q0, s);
    EXPECT_LE(stacked.max_null_residual, 1e-10);
    if (i == 0)
      std::printf("[ figures ] max |J_ee dzeta| of the posture level over the run: %.3g\n", stacked.max_null_residual);
    ASSERT_EQ(single.pos_err.size(), stacked.pos_err.size());
    deviation[i] = 0;
    for (size_t k = 0; k < single.pos_err.size(); ++k)
      deviation[i] = std::max(deviation[i], std::abs(single.pos_err[k] - stacked.pos_err[k]));
  }
  EXPECT_GT(deviation[0], 1e-6);  // the posture level does act
  const double ratio = deviation[1] / deviation[0];
  std::printf(
      "[ figures ] ee error change by the posture level: %.3g m at dt = 0.01 s, %.3g m at 0.005 s (ratio %.3f)\n",
      deviation[0], deviation[1], ratio);
  EXPECT_NEAR(ratio, 0.5, 0.1) << "deviation " << deviation[0] << " at dt = 0.01, " << deviation[1] << " at 0.005";
}

// The regularised inversion of a smooth level (docs/task_priority.md): as a row's activation
// goes to 0 the command goes, continuously, to the command without that row; at activation 1
// with a vanishing regularisation it is the exact equality stack's; and a lower level stays
// in the (soft) null space: it moves the smooth level's rows in proportion to 1 - a.
TEST(TaskPriority, ASmoothLevelIsContinuousInItsActivationAndExactAtFullActivation) {
  const int n = 7;
  const Eigen::MatrixXd J1 = gaussianMatrix(2, n, 51), J2 = gaussianMatrix(3, n, 52);
  const Eigen::VectorXd x1 = gaussianMatrix(2, 1, 53), x2 = gaussianMatrix(3, 1, 54);
  LinearTask ee(J2, x2);
  SolverOptions o;
  o.damping = 1e-6;
  const Eigen::VectorXd free = solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&ee}, n, o);
  LinearTask hard(J1, x1);
  const Eigen::VectorXd exact = solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&hard, &ee}, n, o);
  double last = 0;
  for (double a : {1e-9, 1e-6, 1e-3, 0.1, 0.5, 1.0}) {
    WeightedTask soft(J1, x1, Eigen::VectorXd::Constant(2, a));
    const Eigen::VectorXd z = solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&soft, &ee}, n, o);
    const double from_free = (z - free).norm();
    if (a <= 1e-3) {
      EXPECT_LT(from_free, 10 * a * (1 + exact.norm())) << "a = " << a;  // O(a)
    }
    EXPECT_GE(from_free, last - 1e-9) << "a = " << a;  // moves away from the free command as a grows
    last = from_free;
    if (a == 1.0) {
      EXPECT_LT((z - exact).norm(), 1e-6 * exact.norm());
    }
  }
}

// A smooth level at full activation above an equality level, then an equality level below:
// the product-form projector keeps the bottom level out of both levels above (recursive pinv,
// a vanishing regularisation), as the exact augmented projector does.
TEST(TaskPriority, LevelsBelowASmoothOneStayInTheNullSpaceOfEveryLevelAbove) {
  const int n = 9;
  const Eigen::MatrixXd J1 = gaussianMatrix(2, n, 61), J2 = gaussianMatrix(3, n, 62), J3 = gaussianMatrix(2, n, 63);
  WeightedTask soft(J1, gaussianMatrix(2, 1, 64), Eigen::VectorXd::Ones(2));
  LinearTask middle(J2, gaussianMatrix(3, 1, 65));
  SolverOptions o;
  o.damping = 1e-7;
  const Eigen::VectorXd z2 = solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&soft, &middle}, n, o);
  LinearTask bottom(J3, gaussianMatrix(2, 1, 66));
  const Eigen::VectorXd z3 = solveStack(PriorityScheme::Recursive, SolverMethod::Pinv, {&soft, &middle, &bottom}, n, o);
  const Eigen::VectorXd dz = z3 - z2;
  EXPECT_GT(dz.norm(), 0.1);
  EXPECT_LT((J1 * dz).norm(), 1e-6 * dz.norm());
  EXPECT_LT((J2 * dz).norm(), 1e-6 * dz.norm());
}

}  // namespace
}  // namespace vmsim
