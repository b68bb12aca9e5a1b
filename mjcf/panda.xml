<!-- A Panda-class 7-DOF arm with a parallel gripper, written in MuJoCo Menagerie's style
     (default classes, autolimits, <general> position actuators with affine bias, a tendon
     gripper, a "home" keyframe) with primitive geoms and MuJoCo 2.2.2-valid MJCF.
     Kinematics: Franka's modified DH table (mjcf/panda_dh.yaml): body linkI is DH frame I,
     placed at Rot_x(alpha_{I-1}) Trans_x(a_{I-1}) Trans_z(d_I) in its parent and turning
     about its z. Joint ranges from Franka's datasheet. Masses are Panda-like (about 18 kg),
     inertias those of the geoms. Site "flange": the tool flange (0.107 m beyond frame 7);
     site "tcp": between the fingertips. No collisions (contype 0): a tracking study. -->
<mujoco model="panda">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicit"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>

  <default>
    <geom contype="0" conaffinity="0"/>
    <default class="panda">
      <joint armature="0.1" damping="1" axis="0 0 1" range="-2.8973 2.8973"/>
      <geom type="capsule" size="0.055" material="white"/>
      <general dyntype="none" biastype="affine" ctrlrange="-2.8973 2.8973" forcerange="-87 87"/>
      <default class="wrist">
        <geom size="0.045"/>
        <general forcerange="-12 12"/>
      </default>
      <default class="finger">
        <joint type="slide" axis="0 1 0" range="0 0.04" armature="0" damping="10"/>
        <geom type="box" size="0.01 0.008 0.025" material="black"/>
      </default>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".2 .3 .4" rgb2=".1 .15 .2" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance=".1"/>
    <material name="white" rgba=".92 .92 .92 1"/>
    <material name="black" rgba=".15 .15 .15 1"/>
  </asset>

  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="4 4 .05" material="grid"/>
    <camera name="overview" pos="2.0 -2.0 1.6" xyaxes="1 1 0 -0.35 0.35 0.87"/>
    <body name="target" mocap="true" pos="0.5 0 0.5">
      <geom type="sphere" size=".025" rgba="1 0.1 0.1 0.8"/>
    </body>

    <body name="link0" childclass="panda">
      <geom type="cylinder" fromto="0 0 0 0 0 0.14" size="0.07" mass="2.9"/>
      <body name="link1" pos="0 0 0.333">
        <joint name="joint1"/>
        <geom fromto="0 0 -0.19 0 0 -0.04" mass="4.0"/>
        <body name="link2" quat="1 -1 0 0">
          <joint name="joint2" range="-1.7628 1.7628"/>
          <geom fromto="0 0 0 0 -0.2 0" mass="3.0"/>
          <body name="link3" pos="0 -0.316 0" quat="1 1 0 0">
            <joint name="joint3"/>
            <geom fromto="0 0 -0.12 0.0825 0 0" size="0.05" mass="2.5"/>
            <body name="link4" pos="0.0825 0 0" quat="1 1 0 0">
              <joint name="joint4" range="-3.0718 -0.0698"/>
              <geom fromto="0 0 0 -0.0825 0.2 0" size="0.05" mass="2.5"/>
              <body name="link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
                <joint name="joint5"/>
                <geom class="wrist" fromto="0 0 -0.2 0 0 -0.02" mass="1.5"/>
                <body name="link6" quat="1 1 0 0">
                  <joint name="joint6" range="-0.0175 3.7525"/>
                  <geom class="wrist" fromto="0 0 0 0.088 0 0" mass="1.5"/>
                  <body name="link7" pos="0.088 0 0" quat="1 1 0 0">
                    <joint name="joint7"/>
                    <geom class="wrist" type="cylinder" fromto="0 0 -0.03 0 0 0.107" size="0.04" mass="0.7"/>
                    <site name="flange" pos="0 0 0.107" size="0.01" rgba="0.1 0.9 0.1 1"/>
                    <body name="hand" pos="0 0 0.107" quat="0.9238795 0 0 -0.3826834">
                      <geom type="box" pos="0 0 0.03" size="0.025 0.1 0.03" material="white" mass="0.7"/>
                      <site name="tcp" pos="0 0 0.1034" size="0.01" rgba="0.1 0.9 0.1 1"/>
                      <body name="left_finger" pos="0 0 0.0584">
                        <joint name="finger_joint1" class="finger"/>
                        <geom class="finger" pos="0 0.01 0.025" mass="0.1"/>
                      </body>
                      <body name="right_finger" pos="0 0 0.0584" quat="0 0 0 1">
                        <joint name="finger_joint2" class="finger"/>
                        <geom class="finger" pos="0 0.01 0.025" mass="0.1"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <fixed name="split">
      <joint joint="finger_joint1" coef="0.5"/>
      <joint joint="finger_joint2" coef="0.5"/>
    </fixed>
  </tendon>

  <equality>
    <joint joint1="finger_joint1" joint2="finger_joint2" solimp="0.95 0.99 0.001" solref="0.005 1"/>
  </equality>

  <!-- Joint position servos: force = kp (ctrl - q) - kd q_dot, clipped to forcerange. -->
  <actuator>
    <general class="panda" name="actuator1" joint="joint1" gainprm="4500" biasprm="0 -4500 -450"/>
    <general class="panda" name="actuator2" joint="joint2" gainprm="4500" biasprm="0 -4500 -450" ctrlrange="-1.7628 1.7628"/>
    <general class="panda" name="actuator3" joint="joint3" gainprm="3500" biasprm="0 -3500 -350"/>
    <general class="panda" name="actuator4" joint="joint4" gainprm="3500" biasprm="0 -3500 -350" ctrlrange="-3.0718 -0.0698"/>
    <general class="wrist" name="actuator5" joint="joint5" gainprm="2000" biasprm="0 -2000 -200"/>
    <general class="wrist" name="actuator6" joint="joint6" gainprm="2000" biasprm="0 -2000 -200" ctrlrange="-0.0175 3.7525"/>
    <general class="wrist" name="actuator7" joint="joint7" gainprm="2000" biasprm="0 -2000 -200"/>
    <!-- the gripper: ctrl 0 (closed) .. 255 (open), on the fingers' mean opening -->
    <general class="panda" name="gripper" tendon="split" forcerange="-100 100" ctrlrange="0 255"
             gainprm="0.01568627451" biasprm="0 -100 -10"/>
  </actuator>

  <keyframe>
    <key name="home" qpos="0 0 0 -1.5708 0 1.5708 0.7854 0.04 0.04" ctrl="0 0 0 -1.5708 0 1.5708 0.7854 255"/>
  </keyframe>
</mujoco>
