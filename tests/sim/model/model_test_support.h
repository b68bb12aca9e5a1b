// Inline models for the model-reading tests, written the way users write theirs (MuJoCo
// Menagerie's style: default classes, autolimits, <general> position actuators with affine
// bias, a gripper on slide joints with a tendon actuator, a "home" keyframe, no meshes; and
// a ROS-style URDF: links with <inertial>, <visual> and <collision>, joints with <origin>,
// <axis> and <limit>, a fixed tool link), and a helper that writes a model to a file (the
// loader reads files, as vmsim does).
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

// A 3-DOF arm as ROS describes one (robot_description style): base_link, shoulder_link,
// upper_arm_link, forearm_link, a fixed tool0 (no inertial, as in ROS-Industrial), boxes and
// cylinders for geometry. Lines: shoulder_pan_joint's <joint> is on line 26, its <limit> on 31.
inline const char* kRosStyleUrdf = R"(<?xml version="1.0"?>
<robot name="ros_style_arm">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="4.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <inertial><origin xyz="0 0 0.1"/><mass value="2.0"/>
      <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.004"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <inertial><origin xyz="0.2 0 0"/><mass value="3.0"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.04"/></inertial>
    <collision><origin xyz="0.2 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <inertial><origin xyz="0.15 0 0"/><mass value="1.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/></inertial>
    <collision><origin xyz="0.15 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
  </link>
  <link name="tool0"/>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="150" velocity="3.15"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="150" velocity="3.15"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="100" velocity="3.15"/>
  </joint>
  <joint name="tool0_fixed_joint" type="fixed">
    <parent link="forearm_link"/>
    <child link="tool0"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
</robot>
)";

}  // namespace vmsim::testing
