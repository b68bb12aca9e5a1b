#include "core/control/resolved_rate.h"

#include <gtest/gtest.h>

namespace vmsim {
namespace {

TEST(ResolvedRateLaw, FeedforwardPlusDiagonalFeedback) {
  ResolvedRateLaw law;
  law.gain = Eigen::Vector3d(1, 10, 2);
  const Eigen::Vector3d ff(0.1, 0.2, 0.3), e(1, -1, 0.5);
  Eigen::VectorXd x;
  law.commandedTaskVelocity(ff, e, &x);
  EXPECT_TRUE(x.isApprox(Eigen::Vector3d(1.1, -9.8, 1.3)));
  law.feedforward = false;
  law.commandedTaskVelocity(ff, e, &x);
  EXPECT_TRUE(x.isApprox(Eigen::Vector3d(1, -10, 1)));
  law.open_loop = true;  // the seeds' open loop: x_dot = sigma_d_dot only
  law.commandedTaskVelocity(ff, e, &x);
  EXPECT_TRUE(x.isApprox(ff));
}

TEST(ResolvedRateLaw, SizeMismatchIsAnError) {
  ResolvedRateLaw law;
  law.gain = Eigen::Vector2d(1, 1);
  Eigen::VectorXd x;
  EXPECT_THROW(law.commandedTaskVelocity(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), &x), std::logic_error);
}

}  // namespace
}  // namespace vmsim
