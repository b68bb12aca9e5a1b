// The planar workspace annulus against the DH table of the seeds' 2-link arm.
#include "sim/planar_workspace.h"

#include <gtest/gtest.h>

#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;
using testing::shippedConfig;

TEST(PlanarWorkspace, TwoLinkArmReachesTheAnnulusA1MinusA2ToA1PlusA2) {
  // mjcf/planar2_dh.yaml: a1 = 1.0 m, a2 = 0.75 m; any pose gives the same link lengths.
  for (const char* q0 : {"[0.2, 1.4]", "[0, 0]", "[-2, 3]"}) {
    Plant plant(
        inlineConfig(std::string("model:\n  mjcf: ../mjcf/planar2.xml\n  q0: ") + q0 + "\ntask:\n  space: planar\n"));
    plant.refreshKinematics();
    const auto ws = planarWorkspace(plant);
    ASSERT_TRUE(ws.has_value()) << q0;
    EXPECT_NEAR(ws->inner_radius, 0.25, 1e-12) << q0;
    EXPECT_NEAR(ws->outer_radius, 1.75, 1e-12) << q0;
    EXPECT_NEAR(ws->center.norm(), 0.0, 1e-12) << q0;
  }
}

TEST(PlanarWorkspace, ThreeLinksWithOneLongLinkLeaveAHoleOf2MaxMinusSum) {
  // Links 1.0, 0.3, 0.2 about z: r_out = 1.5, r_in = 2 * 1.0 - 1.5 = 0.5.
  Plant plant(
      inlineConfig("model:\n  dh:\n"
                   "    - {type: revolute, d: 0, a: 1.0, alpha: 0, theta: 0}\n"
                   "    - {type: revolute, d: 0, a: 0.3, alpha: 0, theta: 0.4}\n"
                   "    - {type: revolute, d: 0, a: 0.2, alpha: 0, theta: -0.7}\n"));
  plant.refreshKinematics();
  const auto ws = planarWorkspace(plant);
  ASSERT_TRUE(ws.has_value());
  EXPECT_NEAR(ws->outer_radius, 1.5, 1e-9);
  EXPECT_NEAR(ws->inner_radius, 0.5, 1e-9);
}

TEST(PlanarWorkspace, NoneForASpatialArmOrAVehicle) {
  Plant arm6(shippedConfig("default.yaml"));
  arm6.refreshKinematics();
  EXPECT_FALSE(planarWorkspace(arm6).has_value());
  Plant uvms(shippedConfig("uvms_kinematic.yaml"));
  uvms.refreshKinematics();
  EXPECT_FALSE(planarWorkspace(uvms).has_value());
}

}  // namespace
}  // namespace vmsim
