// Inline models for the model-reading tests, written the way users write theirs (MuJoCo
// Menagerie's style: default classes, autolimits, <general> position actuators with affine
// bias, a gripper on slide joints with a tendon actuator, a "home" keyframe, no meshes),
// and a helper that writes a model to a file (the loader reads files, as vmsim does).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace vmsim::testing {

// Writes `text` to a file `name` under a fresh temporary directory of this test; returns the path.
inline std::string writeModelFile(const std::string& name, const std::string& text) {
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = ::testing::TempDir() + "vmsim_model_" + t->test_suite_name() + "_" + t->name();
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// A 4-DOF arm with a two-finger gripper: joints j1..j4 lead to the hand; finger_left and
// finger_right slide in the hand. Position servos on j1..j4, one tendon actuator on the
// fingers. Joint j2's range excludes 0, so qpos0 starts outside it; "home" is inside.
inline const char* kMenagerieStyleArm = R"(<mujoco model="menagerie_style_arm">
  <compiler angle="radian" autolimits="true"/>
  <option integrator="implicitfast"/>
  <default>
    <default class="arm">
      <joint axis="0 0 1" armature="0.05" damping="1" range="-2.9 2.9"/>
      <geom type="capsule" size="0.04" contype="0" conaffinity="0" density="1500"/>
      <general biastype="affine" gainprm="800" biasprm="0 -800 -80" ctrlrange="-2.9 2.9" forcerange="-80 80"/>
      <default class="finger">
        <joint type="slide" axis="0 1 0" range="0 0.04" damping="5"/>
        <geom type="box" size="0.01 0.005 0.02" density="1000"/>
      </default>
    </default>
  </default>
  <worldbody>
    <light pos="0 0 3"/>
    <body name="base" childclass="arm">
      <geom type="cylinder" size="0.06 0.03"/>
      <body name="l1" pos="0 0 0.1">
        <joint name="j1"/>
        <geom fromto="0 0 0 0 0 0.2"/>
        <body name="l2" pos="0 0 0.2">
          <joint name="j2" axis="0 1 0" range="0.2 2.5"/>
          <geom fromto="0 0 0 0.3 0 0"/>
          <body name="l3" pos="0.3 0 0">
            <joint name="j3" axis="0 1 0"/>
            <geom fromto="0 0 0 0.25 0 0"/>
            <body name="hand" pos="0.25 0 0">
              <joint name="j4" axis="1 0 0"/>
              <geom type="box" size="0.02 0.05 0.02"/>
              <site name="grasp" pos="0.08 0 0"/>
              <body name="finger_left" pos="0.04 0.01 0">
                <joint name="finger_left" class="finger"/>
                <geom class="finger"/>
              </body>
              <body name="finger_right" pos="0.04 -0.01 0" quat="0 1 0 0">
                <joint name="finger_right" class="finger"/>
                <geom class="finger"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="grip"><joint joint="finger_left" coef="0.5"/><joint joint="finger_right" coef="0.5"/></fixed>
  </tendon>
  <equality><joint joint1="finger_left" joint2="finger_right"/></equality>
  <actuator>
    <general class="arm" name="a1" joint="j1"/>
    <general class="arm" name="a2" joint="j2" ctrlrange="0.2 2.5"/>
    <general class="arm" name="a3" joint="j3"/>
    <general class="arm" name="a4" joint="j4"/>
    <general class="arm" name="gripper" tendon="grip" ctrlrange="0 255" gainprm="0.0157" biasprm="0 -100 -10"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0.3 0.9 -1.2 0 0.02 0.02" ctrl="0.3 0.9 -1.2 0 255"/>
    <key name="reach" qpos="-0.5 0.5 -0.4 0.2 0.04 0.04" ctrl="-0.5 0.5 -0.4 0.2 255"/>
  </keyframe>
</mujoco>
)";

}  // namespace vmsim::testing
