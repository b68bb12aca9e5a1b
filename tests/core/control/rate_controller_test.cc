// The controller as a whole (stack -> scheme -> velocity limits -> range guarantee) in
// closed loop on the 7-DOF DH arm with the iiwa-class ranges, integrated exactly as kinematic
// mode does (q += q_dot dt for hinges): the default stack without ranges is the seeds' law
// bit for bit; on many random targets, reachable and not, no joint ever leaves its range;
// where the target is reachable inside the ranges, avoidance settles it where the guarantee
// alone loses it.
#include "core/control/rate_controller.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/solvers/jacobian_measures.h"
#include "tests/core/tasks/task_test_support.h"

namespace vmsim {
namespace {

RateControllerSettings arm7Settings(TaskSpace space, const Eigen::VectorXd& q0, const JointRanges& ranges) {
  RateControllerSettings s;
  s.task = space;
  s.method = SolverMethod::Dls;
  s.gain = Eigen::VectorXd::Constant(1, 2.0);
  s.model.q0 = q0;
  s.model.revolute.assign(7, true);
  s.ranges = ranges;
  s.speed_limit = Eigen::VectorXd();
  return s;
}

TEST(RateController, WithoutRangesTheDefaultStackIsTheSeedsLawBitForBit) {
  const DhChain chain(test::arm7Rows());
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.3);
  for (SolverMethod method : {SolverMethod::Pinv, SolverMethod::Dls, SolverMethod::Transpose}) {
    RateControllerSettings s = arm7Settings(TaskSpace::Pose, q, JointRanges::unlimited(7));
    s.method = method;
    RateController c(s, 7);
    EXPECT_EQ(c.tasks().size(), 1u);
    TargetState target;
    target.p = Eigen::Vector3d(0.3, 0.2, 0.8);
    target.v = Eigen::Vector3d(0.1, 0, 0);
    Matrix6Xd J;
    Eigen::VectorXd qs;
    const TaskInputs in = test::armInputs(chain, q, target, &J, &qs);
    const RateCommand& cmd = c.tick(in, 0.01);
    Eigen::VectorXd e, sd;
    Frame d;
    d.p = target.p;
    d.R = target.R;
    taskError(TaskSpace::Pose, d, in.ee, &e);
    taskVelocity(TaskSpace::Pose, target.v, target.w, &sd);
    SolveResult direct;
    makeSolver(method, {})->solve(J, sd + 2.0 * e, &direct);
    EXPECT_EQ(cmd.zeta, direct.zeta) << toString(method);
    EXPECT_FALSE(cmd.range_guard_acted);
  }
}

// The ee Jacobian the controller exposes after a tick is the task rows of that tick's twist
// Jacobian (what log.csv's measures are of), and JacobianMeasurer's measures of it are those of
// an independent JacobiSVD, for each solver, at two poses.
TEST(RateController, EeJacobianIsTheTicksTaskRowsAndItsMeasuresAreItsSingularValues) {
  const DhChain chain(test::arm7Rows());
  JacobianMeasurer measurer;
  for (SolverMethod method : {SolverMethod::Dls, SolverMethod::Pinv, SolverMethod::Transpose, SolverMethod::Wdls}) {
    for (TaskSpace space : {TaskSpace::Pose, TaskSpace::Position}) {
      const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(7, 0.3);
      RateControllerSettings s = arm7Settings(space, q0, JointRanges::unlimited(7));
      s.method = method;
      RateController c(s, 7);
      TargetState target;
      target.p = Eigen::Vector3d(0.3, 0.2, 0.8);
      for (double dq : {0.0, 0.4}) {
        const Eigen::VectorXd q = q0 + Eigen::VectorXd::LinSpaced(7, 0.0, dq);
        Matrix6Xd J;
        Eigen::VectorXd qs;
        c.tick(test::armInputs(chain, q, target, &J, &qs), 0.01);
        const Eigen::MatrixXd Jt = space == TaskSpace::Pose ? Eigen::MatrixXd(J) : Eigen::MatrixXd(J.topRows(3));
        EXPECT_EQ(c.eeJacobian(), Jt) << toString(method);
        const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(Jt).singularValues();
        const double smin = sv.minCoeff();
        const JacobianMeasures m = measurer.of(c.eeJacobian());
        EXPECT_NEAR(m.sigma_min, smin, 1e-12 * smin) << toString(method) << " dq " << dq;
        EXPECT_NEAR(m.manipulability, sv.prod(), 1e-12 * sv.prod()) << toString(method);
        EXPECT_NEAR(m.condition, sv.maxCoeff() / smin, 1e-10 * sv.maxCoeff() / smin) << toString(method);
      }
    }
  }
}

struct Outcome {
  double final_err = 0;
  double worst_excursion = 0;  // max over ticks and joints of how far outside [lo, hi] (<= 0 inside)
  int guard_ticks = 0;
};

Outcome runToTarget(const DhChain& chain, const JointRanges& ranges, TaskSpace space, bool avoidance, Eigen::VectorXd q,
                    const Eigen::Isometry3d& goal, double duration) {
  RateControllerSettings s = arm7Settings(space, q, ranges);
  if (avoidance) {  // [joint_limits, ee]; without: [ee] with the guarantee alone
    TaskParams limits;
    limits.type = TaskType::JointLimits;
    limits.margin = 0.1;
    limits.gain = Eigen::VectorXd::Constant(1, 2.0);
    s.tasks.insert(s.tasks.begin(), limits);
  }
  RateController c(s, 7);
  TargetState target;
  target.p = goal.translation();
  target.R = goal.linear();
  Outcome o;
  Matrix6Xd J;
  Eigen::VectorXd qs;
  const double dt = 0.01;
  const long ticks = std::lround(duration / dt);
  for (long k = 0; k <= ticks; ++k) {
    const RateCommand& cmd = c.tick(test::armInputs(chain, q, target, &J, &qs), dt);
    o.final_err = cmd.pos_err + cmd.ori_err * 0.1;  // 1 mm ~ 0.01 rad
    if (cmd.range_guard_acted) ++o.guard_ticks;
    if (k == ticks) break;
    q += cmd.zeta * dt;
    for (int j = 0; j < 7; ++j)
      o.worst_excursion = std::max(o.worst_excursion, std::max(ranges.lo[j] - q[j], q[j] - ranges.hi[j]));
  }
  return o;
}

TEST(RateControllerClosedLoop, NoJointEverLeavesItsRangeAndAvoidanceSettlesWhereTheGuaranteeAloneLosesIt) {
  const std::vector<DhRow> rows = test::arm7Rows();
  const DhChain chain(rows);
  const JointRanges ranges = test::rangesOf(rows);
  std::mt19937 rng(2024);
  int reachable = 0, settled_avoid = 0, settled_guard_only = 0, saved = 0;
  double worst = -1;
  for (TaskSpace space : {TaskSpace::Position, TaskSpace::Pose}) {
    for (int trial = 0; trial < 24; ++trial) {
      // start and goal configurations inside the ranges; every fourth goal is out of reach
      const Eigen::VectorXd q0 = test::uniformVector(&rng, 0.8 * ranges.lo, 0.8 * ranges.hi);
      const Eigen::VectorXd qg = test::uniformVector(&rng, 0.95 * ranges.lo, 0.95 * ranges.hi);
      Eigen::Isometry3d goal = chain.forward(qg);
      const bool reach = trial % 4 != 3;
      if (!reach) goal.translation() = goal.translation().normalized() * 1.6;  // beyond the 1.27 m reach
      const Outcome guard_only = runToTarget(chain, ranges, space, false, q0, goal, 8.0);
      const Outcome avoid = runToTarget(chain, ranges, space, true, q0, goal, 8.0);
      worst = std::max({worst, guard_only.worst_excursion, avoid.worst_excursion});
      EXPECT_LE(guard_only.worst_excursion, 1e-9) << toString(space) << " trial " << trial;
      EXPECT_LE(avoid.worst_excursion, 1e-9) << toString(space) << " trial " << trial;
      if (!reach) continue;
      ++reachable;
      const bool a = avoid.final_err <= 1e-3, g = guard_only.final_err <= 1e-3;
      settled_avoid += a;
      settled_guard_only += g;
      saved += a && !g;
    }
  }
  std::printf(
      "[ figures ] %d reachable targets: settled <= 1 mm with avoidance %d, guarantee alone %d; "
      "saved by avoidance %d; worst excursion %.3g rad\n",
      reachable, settled_avoid, settled_guard_only, saved, worst);
  EXPECT_GT(saved, 0);
  EXPECT_GT(settled_avoid, settled_guard_only);
}

}  // namespace
}  // namespace vmsim
