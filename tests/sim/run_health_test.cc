// The measured conditions a run reports beside its status (sim/run_health.h), each shown to
// hold on a run where theory says it must and to stay silent on the same run without the
// cause: an unreachable target never settles; a torque limit below what the motion needs
// saturates the joints and leaves the velocity loop behind its command; an arm pressed
// against a wall it does not know about, and a wheeled base whose caster drags on a floor with
// friction, touch what the controller does not model.
#include "sim/run_health.h"

#include <algorithm>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "sim/experiment.h"
#include "tests/sim/model/model_test_support.h"
#include "tests/sim/sim_test_support.h"

namespace vmsim {
namespace {

using testing::inlineConfig;
using testing::repoPath;
using testing::shippedConfig;

const RunWarning* find(const RunResult& r, const std::string& kind) {
  const auto it =
      std::find_if(r.warnings.begin(), r.warnings.end(), [&](const RunWarning& w) { return w.kind == kind; });
  return it == r.warnings.end() ? nullptr : &*it;
}

RunResult run(const Config& c) { return runExperiment(c, RunOptions{}); }

TEST(RunHealth, AnUnreachableTargetNeverSettles) {
  const RunResult outside = run(shippedConfig("planar_dls_outside.yaml"));
  ASSERT_NE(find(outside, "not_settled"), nullptr);
  EXPECT_NE(find(outside, "not_settled")->message.find("metrics.settle_threshold = 0.01 m"), std::string::npos);
  EXPECT_EQ(find(run(shippedConfig("planar_dls_inside.yaml")), "not_settled"), nullptr);
}

// The 6-DOF arm in dynamic mode with its joint torques clipped at 0.2 N m: gravity alone needs
// more, so the torque loop sits at its limit and the joints fall behind the command.
TEST(RunHealth, ATorqueLimitBelowTheMotionsNeedSaturatesAndTheLoopFallsBehind) {
  const RunResult clipped = run(shippedConfig("arm6_dynamic.yaml", {"sim.duration=3", "low_level.torque_limit=0.2"}));
  ASSERT_NE(find(clipped, "saturation"), nullptr);
  EXPECT_NE(find(clipped, "saturation")->message.find("low_level.torque_limit = 0.2"), std::string::npos);
  ASSERT_NE(find(clipped, "velocity_loop"), nullptr);
  const RunResult free = run(shippedConfig("arm6_dynamic.yaml", {"sim.duration=3"}));
  EXPECT_EQ(find(free, "saturation"), nullptr);
  EXPECT_EQ(find(free, "velocity_loop"), nullptr);
}

const char* kArmAndWall = R"(<mujoco model="arm_and_wall">
  <default>
    <joint type="hinge" axis="0 0 1" damping="0.1"/>
    <geom type="capsule" size="0.03" density="500"/>
  </default>
  <worldbody>
    WALL
    <body name="l1">
      <joint name="j1"/>
      <geom name="link1" fromto="0 0 0 0.4 0 0"/>
      <body name="l2" pos="0.4 0 0">
        <joint name="j2"/>
        <geom name="link2" fromto="0 0 0 0.3 0 0"/>
        <site name="ee" pos="0.3 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

Config armAndWall(bool wall) {
  std::string model = kArmAndWall;
  model.replace(model.find("WALL"), 4,
                wall ? R"(<geom name="wall" type="box" pos="0.45 0.28 0" size="0.05 0.05 0.2"/>)" : "");
  const std::string path = testing::writeModelFile(wall ? "wall.xml" : "open.xml", model);
  return inlineConfig("model:\n  mjcf: " + path +
                      "\n  q0: [0, 0]\nsim:\n  mode: dynamic\n  duration: 3\n"
                      "task:\n  space: planar\ntarget:\n  path: static\n  point: [0.1, 0.6, 0]\n");
}

TEST(RunHealth, AnArmPressedAgainstAWallItDoesNotModelIsNamed) {
  const RunResult hit = run(armAndWall(true));
  ASSERT_NE(find(hit, "contact"), nullptr);
  EXPECT_NE(find(hit, "contact")->message.find("touched geom 'wall'"), std::string::npos)
      << find(hit, "contact")->message;
  EXPECT_EQ(find(run(armAndWall(false)), "contact"), nullptr);
}

// The shipped wheeled base with its casters and floor as users often write them (condim 3,
// friction 1): the casters drag, the base does not follow its command, and the run says so.
TEST(RunHealth, ACasterDraggingOnAFloorWithFrictionIsNamed) {
  std::ifstream in(repoPath("mjcf/wheeled_arm.xml"));
  std::string model((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string frictionless = "condim=\"1\" friction=\"0 0 0\"";
  for (size_t at; (at = model.find(frictionless)) != std::string::npos;) {
    model.replace(at, frictionless.size(), "friction=\"1 0.005 0.0001\"");
  }
  model.replace(model.find("condim=\"1\" friction=\"1 0.005"), 10, "condim=\"3\"");
  const std::string path = testing::writeModelFile("wheeled_floor.xml", model);
  const RunResult drag = run(shippedConfig("wheeled_dynamic.yaml", {"model.mjcf=" + path, "sim.duration=5"}));
  ASSERT_NE(find(drag, "contact"), nullptr);
  EXPECT_NE(find(drag, "contact")->message.find("caster_"), std::string::npos) << find(drag, "contact")->message;
  EXPECT_NE(find(drag, "contact")->message.find("condim=\"1\""), std::string::npos);
  const RunResult shipped = run(shippedConfig("wheeled_dynamic.yaml", {"sim.duration=5"}));
  EXPECT_EQ(find(shipped, "contact"), nullptr);
  EXPECT_EQ(find(shipped, "velocity_loop"), nullptr);
}

// Every shipped dynamic config runs without a measured warning: the thresholds do not fire on
// the experiments vmsim ships as working.
TEST(RunHealth, ShippedDynamicConfigsRunWithoutMeasuredWarnings) {
  for (const char* name :
       {"arm6_dynamic.yaml", "uvms_dynamic.yaml", "wheeled_dynamic.yaml", "panda_dynamic.yaml", "ur5e_dynamic.yaml"}) {
    const RunResult r = run(shippedConfig(name));
    for (const RunWarning& w : r.warnings) {
      EXPECT_TRUE(w.kind == "model_rewrite" || w.kind == "drive") << name << ": " << w.kind << ": " << w.message;
    }
  }
}

}  // namespace
}  // namespace vmsim
