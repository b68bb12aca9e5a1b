// Targets: the analytic velocity, acceleration and angular velocity equal central finite
// differences of the analytic position and orientation.
#include "core/control/target.h"

#include <gtest/gtest.h>

#include "core/kinematics/rotation.h"

namespace vmsim {
namespace {

std::vector<TargetSpec> movingSpecs() {
  std::vector<TargetSpec> specs;
  TargetSpec line;
  line.path = TargetPath::Line;
  line.point = {0.1, 0.2, 0.3};
  line.velocity = {0.05, -0.02, 0.01};
  specs.push_back(line);
  TargetSpec circle;
  circle.path = TargetPath::Circle;
  circle.point = {0.4, 0, 0.3};
  circle.radius = 0.15;
  circle.normal = {0.2, 0.1, 1.0};
  circle.period = 3.0;
  circle.phase = 0.4;
  specs.push_back(circle);
  TargetSpec eight = circle;
  eight.path = TargetPath::Figure8;
  eight.amplitude = {0.2, 0.1};
  specs.push_back(eight);
  return specs;
}

TEST(Target, VelocityAndAccelerationAreDerivativesOfPosition) {
  const double h = 1e-5;
  for (const TargetSpec& spec : movingSpecs()) {
    const Target target(spec);
    for (double t : {0.0, 0.37, 1.9, 4.2}) {
      const TargetState s = target.at(t), sp = target.at(t + h), sm = target.at(t - h);
      EXPECT_LT((s.v - (sp.p - sm.p) / (2 * h)).norm(), 1e-8) << toString(spec.path) << " t=" << t;
      EXPECT_LT((s.a - (sp.v - sm.v) / (2 * h)).norm(), 1e-6) << toString(spec.path) << " t=" << t;
    }
  }
}

TEST(Target, CircleStaysOnItsCircle) {
  TargetSpec spec = movingSpecs()[1];
  const Target target(spec);
  const Eigen::Vector3d n = spec.normal.normalized();
  for (double t = 0; t < 3; t += 0.1) {
    const Eigen::Vector3d r = target.at(t).p - spec.point;
    EXPECT_NEAR(r.norm(), spec.radius, 1e-12);
    EXPECT_NEAR(r.dot(n), 0.0, 1e-12);
  }
  EXPECT_LT((target.at(0.0).p - target.at(spec.period).p).norm(), 1e-12);
}

TEST(Target, FollowOrientationAngularVelocityIsDerivativeOfRotation) {
  const double h = 1e-5;
  for (TargetSpec spec : movingSpecs()) {
    spec.orientation = OrientationMode::Follow;
    spec.rpy = {0.1, 0.2, 0.3};
    const Target target(spec);
    for (double t : {0.1, 1.3, 2.6}) {
      const TargetState s = target.at(t);
      // w (world) from R(t+h) R(t-h)^T = exp([w] 2h)
      const Eigen::Vector3d w_fd = rotationVector(target.at(t + h).R * target.at(t - h).R.transpose()) / (2 * h);
      EXPECT_LT((s.w - w_fd).norm(), 1e-6) << toString(spec.path) << " t=" << t;
      EXPECT_NEAR(s.R.determinant(), 1.0, 1e-12);
      // the path frame's x axis is along the velocity (before the rpy offset)
      const Eigen::Matrix3d R_path = s.R * rotationFromRpy(0.1, 0.2, 0.3).transpose();
      EXPECT_LT((R_path.col(0) - s.v.normalized()).norm(), 1e-12);
    }
  }
}

TEST(Target, WaypointsArePiecewiseLinearAndHeld) {
  TargetSpec spec;
  spec.path = TargetPath::Waypoints;
  spec.waypoints = {{1.0, {0, 0, 0}}, {3.0, {2, 0, 0}}, {4.0, {2, 1, 0}}};
  const Target target(spec);
  EXPECT_TRUE(target.at(0.5).p.isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(target.at(0.5).v.isZero());
  EXPECT_TRUE(target.at(2.0).p.isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(target.at(2.0).v.isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(target.at(3.5).v.isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(target.at(9.0).p.isApprox(Eigen::Vector3d(2, 1, 0)));
  EXPECT_TRUE(target.at(9.0).v.isZero());
}

TEST(Target, InconsistentSpecsArePreconditionViolations) {
  TargetSpec spec;
  spec.normal = Eigen::Vector3d::Zero();
  EXPECT_THROW(Target{spec}, std::logic_error);
  spec = TargetSpec();
  spec.path = TargetPath::Waypoints;
  spec.waypoints = {{1.0, {0, 0, 0}}, {1.0, {1, 0, 0}}};
  EXPECT_THROW(Target{spec}, std::logic_error);
  spec = TargetSpec();
  spec.path = TargetPath::Static;
  spec.orientation = OrientationMode::Follow;
  EXPECT_THROW(Target{spec}, std::logic_error);
}

}  // namespace
}  // namespace vmsim
