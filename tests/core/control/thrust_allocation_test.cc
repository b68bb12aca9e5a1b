// Thrust allocation (core/control/thrust_allocation.h) on two real layouts written here from
// their geometry: an over-actuated ROV (8 thrusters, 4 vectored horizontal at 45 deg and 4
// vertical, BlueROV2 Heavy class) and an under-actuated AUV (5 thrusters: 2 surge, 1 sway,
// 2 heave; no roll authority, Girona 500 class). Fixed random seeds.
#include "core/control/thrust_allocation.h"

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace vmsim {
namespace {

Eigen::Matrix<double, 6, 1> thrusterColumn(const Eigen::Vector3d& p, const Eigen::Vector3d& dir) {
  Eigen::Matrix<double, 6, 1> c;
  c << dir, p.cross(dir);
  return c;
}

// 8 thrusters; all six DOFs actuated. Bounds of a T200-class thruster: -40 .. 50 N.
Eigen::MatrixXd rovLayout() {
  const double s = 1.0 / std::sqrt(2.0);
  Eigen::MatrixXd B(6, 8);
  B.col(0) = thrusterColumn({0.156, -0.111, 0}, {s, s, 0});
  B.col(1) = thrusterColumn({0.156, 0.111, 0}, {s, -s, 0});
  B.col(2) = thrusterColumn({-0.156, -0.111, 0}, {s, -s, 0});
  B.col(3) = thrusterColumn({-0.156, 0.111, 0}, {s, s, 0});
  B.col(4) = thrusterColumn({0.12, -0.218, 0.05}, {0, 0, 1});
  B.col(5) = thrusterColumn({0.12, 0.218, 0.05}, {0, 0, -1});
  B.col(6) = thrusterColumn({-0.12, -0.218, 0.05}, {0, 0, -1});
  B.col(7) = thrusterColumn({-0.12, 0.218, 0.05}, {0, 0, 1});
  return B;
}

// 5 thrusters; rows surge, sway, heave, pitch, yaw (the roll row of B is zero).
Eigen::MatrixXd auvLayout() {
  Eigen::MatrixXd B(6, 5);
  B.col(0) = thrusterColumn({-0.6, 0.35, 0}, {1, 0, 0});
  B.col(1) = thrusterColumn({-0.6, -0.35, 0}, {1, 0, 0});
  B.col(2) = thrusterColumn({0.1, 0, 0}, {0, 1, 0});
  B.col(3) = thrusterColumn({0.5, 0, 0}, {0, 0, 1});
  B.col(4) = thrusterColumn({-0.5, 0, 0}, {0, 0, 1});
  Eigen::MatrixXd S(5, 5);
  for (int r = 0, i = 0; i < 6; ++i) {
    if (i != 3) S.row(r++) = B.row(i);
  }
  return S;
}

struct Layout {
  Eigen::MatrixXd B;
  Eigen::VectorXd lo, hi;
};
Layout rov() { return {rovLayout(), Eigen::VectorXd::Constant(8, -40), Eigen::VectorXd::Constant(8, 50)}; }
Layout auv() { return {auvLayout(), Eigen::VectorXd::Constant(5, -60), Eigen::VectorXd::Constant(5, 60)}; }

// A command within the bounds with `at_bounds` entries exactly at one of their bounds.
Eigen::VectorXd randomCommand(const Layout& l, int at_bounds, std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd u(l.B.cols());
  for (Eigen::Index j = 0; j < u.size(); ++j) u(j) = l.lo(j) + unit(*rng) * (l.hi(j) - l.lo(j));
  for (int c = 0; c < at_bounds; ++c) {
    const Eigen::Index j = static_cast<Eigen::Index>(unit(*rng) * static_cast<double>(u.size())) % u.size();
    u(j) = unit(*rng) < 0.5 ? l.lo(j) : l.hi(j);
  }
  return u;
}

bool within(const Layout& l, const Eigen::VectorXd& u) {
  return (u.array() >= l.lo.array()).all() && (u.array() <= l.hi.array()).all();
}

// Any wrench B u_true with u_true in the box is attainable: the allocation reproduces it to
// 1e-9, within the bounds, also when the pseudo-inverse would leave the box (then the
// active-set iterations redistribute through B's null space). Clipping the pseudo-inverse
// instead misses those wrenches by far more (checked on the same samples).
TEST(ThrustAllocation, AttainableWrenchesAreReproducedExactlyWithinTheBounds) {
  for (const Layout& l : {rov(), auv()}) {
    ThrustAllocator alloc(l.B, l.lo, l.hi, Eigen::VectorXd::Ones(l.B.cols()));
    const Eigen::MatrixXd pinv = l.B.completeOrthogonalDecomposition().pseudoInverse();
    std::mt19937 rng(25);
    int redistributed = 0;
    double clipped_worst = 0;
    Eigen::VectorXd u(l.B.cols());
    for (int trial = 0; trial < 300; ++trial) {
      const Eigen::VectorXd w = l.B * randomCommand(l, trial % 4, &rng);
      const AllocationResult r = alloc.allocate(w, u);
      ASSERT_EQ(r.scale, 1.0) << trial << ": s = 1 - " << 1.0 - r.scale << " after " << r.iterations << " iterations";
      EXPECT_LE((l.B * u - w).norm(), 1e-9 * (1 + w.norm())) << trial;
      EXPECT_TRUE(within(l, u)) << trial;
      if (r.iterations > 0) {
        ++redistributed;
        const Eigen::VectorXd clipped = (pinv * w).cwiseMax(l.lo).cwiseMin(l.hi);
        clipped_worst = std::max(clipped_worst, (l.B * clipped - w).norm());
      }
    }
    if (l.B.cols() > l.B.rows()) {  // over-actuated: many samples needed the redistribution
      EXPECT_GT(redistributed, 50);
      EXPECT_GT(clipped_worst, 1.0);  // [N or N m]: what per-thruster clipping would have missed
    }
  }
}

// The largest s for which s w is attainable, found independently for the ROV: B has a
// 2-dimensional null space N, so s w is attainable iff the polygon {z : lo <= s u_p + N z <= hi}
// is not empty, i.e. iff one of the intersections of two of its 16 edge lines satisfies all
// 16 constraints. Bisection on s.
double largestAttainableScale(const Layout& l, const Eigen::VectorXd& w) {
  const Eigen::MatrixXd N = l.B.fullPivLu().kernel();
  const Eigen::VectorXd u_p = l.B.completeOrthogonalDecomposition().pseudoInverse() * w;
  const Eigen::Index m = l.B.cols();
  auto feasible = [&](double s) {
    // rows: N z <= hi - s u_p and -N z <= s u_p - lo
    Eigen::MatrixXd A(2 * m, 2);
    Eigen::VectorXd b(2 * m);
    A << N, -N;
    b << l.hi - s * u_p, s * u_p - l.lo;
    for (Eigen::Index i = 0; i < 2 * m; ++i) {
      for (Eigen::Index j = i + 1; j < 2 * m; ++j) {
        Eigen::Matrix2d M;
        M << A.row(i), A.row(j);
        if (std::abs(M.determinant()) < 1e-12) continue;
        const Eigen::Vector2d z = M.inverse() * Eigen::Vector2d(b(i), b(j));
        if (((A * z - b).array() <= 1e-9).all()) return true;
      }
    }
    return false;
  };
  double lo = 0, hi = 1;
  for (int k = 0; k < 50; ++k) (feasible(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  return lo;
}

// A square layout has one command per wrench, v = B^-1 w: s_max = min_j bound_j / v_j.
double squareLayoutScale(const Layout& l, const Eigen::VectorXd& w) {
  const Eigen::VectorXd v = l.B.lu().solve(w);
  double s = 1.0;
  for (Eigen::Index j = 0; j < v.size(); ++j) s = std::min(s, (v(j) > 0 ? l.hi(j) : l.lo(j)) / v(j));
  return s;
}

// A wrench beyond the thrusters' reach is scaled down: B u = s w exactly (its direction on
// the actuated DOFs is kept) with s the largest attainable scale, never clipped per thruster.
TEST(ThrustAllocation, UnattainableWrenchesKeepTheirDirectionAtTheLargestScale) {
  for (const Layout& l : {rov(), auv()}) {
    ThrustAllocator alloc(l.B, l.lo, l.hi, Eigen::VectorXd::Ones(l.B.cols()));
    std::mt19937 rng(7);
    Eigen::VectorXd u(l.B.cols());
    int unattainable = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const Eigen::VectorXd w = 3.0 * (l.B * randomCommand(l, 2, &rng));
      const double s_max = l.B.cols() == l.B.rows() ? squareLayoutScale(l, w) : largestAttainableScale(l, w);
      if (s_max > 0.999) continue;  // 3 times a small command can still be within reach
      ++unattainable;
      const AllocationResult r = alloc.allocate(w, u);
      ASSERT_LT(r.scale, 1.0) << trial;
      EXPECT_LE((l.B * u - r.scale * w).norm(), 1e-9 * (1 + w.norm())) << trial;
      EXPECT_TRUE(within(l, u)) << trial;
      EXPECT_TRUE(r.at_bound) << trial;
      EXPECT_NEAR(r.scale, s_max, 1e-6) << trial;
      const Eigen::VectorXd Bu = l.B * u;
      EXPECT_NEAR(Bu.dot(w) / (Bu.norm() * w.norm()), 1.0, 1e-12) << trial;  // same direction
    }
    EXPECT_GT(unattainable, 40);
  }
}

// Six unit-axis thrusters at the origin (the idealised UVMS): B = I, and the allocation of
// a wrench inside the ranges is the wrench itself, bit for bit (the six-axis model's former
// ctrl = w / gear with gear 1).
TEST(ThrustAllocation, SixUnitAxesGiveTheWrenchItself) {
  Eigen::VectorXd lo(6), hi(6);
  lo << -400, -400, -400, -150, -150, -150;
  hi = -lo;
  ThrustAllocator alloc(Eigen::MatrixXd::Identity(6, 6), lo, hi, Eigen::VectorXd::Ones(6));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd u(6), w(6);
  for (int trial = 0; trial < 100; ++trial) {
    for (int i = 0; i < 6; ++i) w(i) = unit(rng) * hi(i);
    const AllocationResult r = alloc.allocate(w, u);
    EXPECT_EQ(r.iterations, 0);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(u(i), w(i));
  }
}

// Unsaturated, u is the weighted minimum-norm solution W^-1 B^T (B W^-1 B^T)^-1 w: a large
// weight on one thruster moves its share to the others (the wrench stays exact).
TEST(ThrustAllocation, WeightsShiftThrustBetweenThrusters) {
  const Layout l = rov();
  Eigen::VectorXd weights = Eigen::VectorXd::Ones(8);
  weights(0) = 100;
  ThrustAllocator even(l.B, l.lo, l.hi, Eigen::VectorXd::Ones(8)), spared(l.B, l.lo, l.hi, weights);
  const Eigen::VectorXd w = l.B * Eigen::VectorXd::Constant(8, 5.0);
  Eigen::VectorXd u_even(8), u_spared(8);
  even.allocate(w, u_even);
  spared.allocate(w, u_spared);
  const Eigen::MatrixXd Wi = weights.cwiseInverse().asDiagonal();
  const Eigen::VectorXd expected = Wi * l.B.transpose() * (l.B * Wi * l.B.transpose()).ldlt().solve(w);
  EXPECT_LE((u_spared - expected).norm(), 1e-10 * expected.norm());
  EXPECT_LE((l.B * u_spared - w).norm(), 1e-9 * w.norm());
  EXPECT_LT(std::abs(u_spared(0)), 0.1 * std::abs(u_even(0)));
}

}  // namespace
}  // namespace vmsim
