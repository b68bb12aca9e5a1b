// Joint ranges read from models written the way users write them: limited through a default
// class, through <compiler angle="radian" autolimits="true"/>, explicitly, and not at all (MuJoCo 2.2.2's
// autolimits is off: a range alone is an error, tested in plant_test).
#include "sim/model/model_joint_ranges.h"

#include <gtest/gtest.h>

#include "sim/model/mujoco_model.h"

namespace vmsim {
namespace {

TEST(ModelJointRanges, DefaultClassesAutolimitsAndExplicitLimitsAreHonoured) {
  const std::string xml = R"(<mujoco>
  <compiler angle="radian" autolimits="true"/>
  <default>
    <default class="arm"><joint type="hinge" limited="true" range="-2 2"/></default>
  </default>
  <worldbody>
    <body name="b1"><joint name="j1" class="arm"/><geom size=".1"/>
      <body name="b2" pos="0 0 .5"><joint name="j2" type="hinge" range="-1 0.5"/><geom size=".1"/>
        <body name="b3" pos="0 0 .5"><joint name="j3" type="slide" limited="true" range="0 0.3"/><geom size=".1"/>
          <body name="b4" pos="0 0 .5"><joint name="j4" type="hinge"/><geom size=".1"/></body>
        </body>
      </body>
    </body>
  </worldbody>
  <keyframe><key name="home" qpos="0.1 0.2 0.1 0"/></keyframe>
</mujoco>)";
  ModelPtr m = loadMjcfString(xml, "user.xml");
  const std::vector<int> ids{0, 1, 2, 3};
  const JointRanges r = modelJointRanges(m.get(), ids);
  EXPECT_DOUBLE_EQ(r.lo[0], -2.0);  // default class
  EXPECT_DOUBLE_EQ(r.hi[0], 2.0);
  EXPECT_DOUBLE_EQ(r.lo[1], -1.0);  // autolimits: a range makes it limited
  EXPECT_DOUBLE_EQ(r.hi[1], 0.5);
  EXPECT_DOUBLE_EQ(r.hi[2], 0.3);  // slide, metres
  EXPECT_FALSE(r.limited(3));      // no range
  EXPECT_EQ(modelJointIsHinge(m.get(), ids), (std::vector<bool>{true, true, false, true}));
}

TEST(ModelJointRanges, WithoutAutolimitsOnlyLimitedJointsHaveRanges) {
  ModelPtr m = loadMjcfString(
      R"(<mujoco><compiler angle="radian"/><worldbody><body><joint type="hinge" limited="false" range="-1 1"/><geom size=".1"/>
    <body><joint type="hinge" limited="true" range="-1 1"/><geom size=".1"/></body></body></worldbody></mujoco>)",
      "x.xml");
  const JointRanges r = modelJointRanges(m.get(), {0, 1});
  EXPECT_FALSE(r.limited(0));
  EXPECT_TRUE(r.limited(1));
}

}  // namespace
}  // namespace vmsim
