<!-- A UR5e-class 6-DOF arm written in MuJoCo Menagerie's style (default classes,
     autolimits, <general> position actuators with affine bias, a "home" keyframe) with
     primitive geoms and MuJoCo 2.2.2-valid MJCF.
     Kinematics: Universal Robots' standard DH table of the UR5e (mjcf/ur5e_dh.yaml): each
     body sits in DH frame i-1 and turns about its z; the next body is at A_i(q = 0).
     Link masses from UR's published UR5e data (kg); inertias those of the geoms.
     Ranges +-2 pi, the elbow +-pi. Site "flange": DH frame 6, the tool flange. -->
<mujoco model="ur5e">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicit"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>

  <default>
    <geom contype="0" conaffinity="0"/>
    <default class="ur5e">
      <joint axis="0 0 1" range="-6.28319 6.28319" armature="0.1" damping="1"/>
      <geom type="capsule" size="0.06" material="grey"/>
      <general biastype="affine" ctrlrange="-6.2831 6.2831" gainprm="2000" biasprm="0 -2000 -400" forcerange="-150 150"/>
      <default class="size3">
        <general gainprm="500" biasprm="0 -500 -100" forcerange="-28 28"/>
        <geom size="0.045"/>
      </default>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".2 .3 .4" rgb2=".1 .15 .2" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance=".1"/>
    <material name="grey" rgba=".7 .72 .75 1"/>
    <material name="blue" rgba=".35 .55 .8 1"/>
  </asset>

  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="4 4 .05" material="grid"/>
    <camera name="overview" pos="2.0 -2.0 1.6" xyaxes="1 1 0 -0.35 0.35 0.87"/>
    <body name="target" mocap="true" pos="0.4 0 0.4">
      <geom type="sphere" size=".025" rgba="1 0.1 0.1 0.8"/>
    </body>

    <body name="base" childclass="ur5e">
      <geom type="cylinder" fromto="0 0 0 0 0 0.05" size="0.075" mass="4.0" material="blue"/>
      <body name="shoulder_link">
        <joint name="shoulder_pan"/>
        <geom type="cylinder" fromto="0 0 0.05 0 0 0.1625" mass="3.761" material="blue"/>
        <body name="upper_arm_link" pos="0 0 0.1625" quat="1 1 0 0">
          <joint name="shoulder_lift"/>
          <geom fromto="0 0 0 -0.425 0 0" mass="8.058"/>
          <body name="forearm_link" pos="-0.425 0 0">
            <joint name="elbow" range="-3.1415 3.1415"/>
            <geom fromto="0 0 0 -0.3922 0 0" size="0.05" mass="2.846"/>
            <body name="wrist_1_link" pos="-0.3922 0 0">
              <joint name="wrist_1"/>
              <geom class="size3" fromto="0 0 0 0 0 0.1333" mass="1.37" material="blue"/>
              <body name="wrist_2_link" pos="0 0 0.1333" quat="1 1 0 0">
                <joint name="wrist_2"/>
                <geom class="size3" fromto="0 0 0 0 0 0.0997" mass="1.3" material="blue"/>
                <body name="wrist_3_link" pos="0 0 0.0997" quat="1 -1 0 0">
                  <joint name="wrist_3"/>
                  <geom class="size3" type="cylinder" fromto="0 0 0 0 0 0.0996" size="0.04" mass="0.365"/>
                  <site name="flange" pos="0 0 0.0996" size="0.01" rgba="0.1 0.9 0.1 1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Joint position servos: force = kp (ctrl - q) - kd q_dot, clipped to forcerange. -->
  <actuator>
    <general class="ur5e" name="shoulder_pan" joint="shoulder_pan"/>
    <general class="ur5e" name="shoulder_lift" joint="shoulder_lift"/>
    <general class="ur5e" name="elbow" joint="elbow" ctrlrange="-3.1415 3.1415"/>
    <general class="size3" name="wrist_1" joint="wrist_1"/>
    <general class="size3" name="wrist_2" joint="wrist_2"/>
    <general class="size3" name="wrist_3" joint="wrist_3"/>
  </actuator>

  <keyframe>
    <key name="home" qpos="-1.5708 -1.5708 1.5708 -1.5708 -1.5708 0" ctrl="-1.5708 -1.5708 1.5708 -1.5708 -1.5708 0"/>
  </keyframe>
</mujoco>
