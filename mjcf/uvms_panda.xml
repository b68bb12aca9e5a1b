<!-- The Panda-class 7-DOF arm of mjcf/panda.xml (Franka's modified DH table and ranges,
     its gripper) mounted upside down under the front of the UVMS hull of mjcf/uvms.xml (a
     240 kg box hull on a free joint, six site thrusters). For kinematic studies of a real
     arm on a floating base (configs/uvms_panda.yaml): the arm is not neutrally buoyant, so
     there is no fluid here. The arm's servos are omitted: the base's thrusters are the only
     actuators. Keyframe "home": hull at the origin, arm in Franka's home posture. -->
<mujoco model="uvms">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="Euler" gravity="0 0 -9.81"/>
  <default>
    <geom contype="0" conaffinity="0" density="1000"/>
    <joint armature="0.01" damping="0.2"/>
    <default class="visual"><geom mass="0" density="0"/></default>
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
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
    <headlight ambient=".35 .4 .45" diffuse=".5 .5 .5"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1=".15 .45 .65" rgb2=".02 .08 .18" width="512" height="512"/>
    <texture name="sand" type="2d" builtin="checker" rgb1=".55 .5 .38" rgb2=".48 .43 .32" width="512" height="512"/>
    <material name="sand" texture="sand" texrepeat="10 10" reflectance="0"/>
    <material name="hull" rgba=".95 .75 .1 1"/>
    <material name="frame" rgba=".2 .2 .25 1"/>
    <material name="thruster" rgba=".1 .1 .1 1"/>
    <material name="link" rgba=".8 .8 .85 1"/>
    <material name="joint" rgba=".25 .3 .35 1"/>
    <material name="white" rgba=".92 .92 .92 1"/>
    <material name="black" rgba=".15 .15 .15 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 6" dir="0 0 -1" directional="true" diffuse=".6 .65 .7"/>
    <light pos="3 -3 4" dir="-1 1 -1" diffuse=".3 .3 .3" castshadow="false"/>
    <geom name="seabed" type="plane" pos="0 0 -2.5" size="12 12 .1" material="sand"/>
    <camera name="overview" pos="3.2 -4.2 1.6" xyaxes="0.8 0.6 0 -0.2 0.27 0.94"/>
    <body name="target" mocap="true" pos="1 0 -0.5">
      <geom type="sphere" size=".04" rgba="1 0.1 0.1 0.8" contype="0" conaffinity="0" mass="0" density="0"/>
    </body>

    <!-- vehicle frame B: origin at the hull centre, x forward, z up -->
    <body name="vehicle" pos="0 0 0">
      <freejoint name="vehicle_free"/>
      <camera name="follow" mode="trackcom" pos="2.5 -3.5 1.5" xyaxes="0.81 0.58 0 -0.2 0.28 0.94"/>
      <geom name="hull" type="box" size=".5 .3 .2" material="hull"/>
      <geom class="visual" type="box" pos="0 0 .215" size=".48 .28 .015" material="frame"/>
      <geom class="visual" type="cylinder" pos="-.52 .2 0" zaxis="1 0 0" size=".06 .05" material="thruster"/>
      <geom class="visual" type="cylinder" pos="-.52 -.2 0" zaxis="1 0 0" size=".06 .05" material="thruster"/>
      <geom class="visual" type="cylinder" pos=".3 .32 0" zaxis="0 1 0" size=".05 .03" material="thruster"/>
      <geom class="visual" type="cylinder" pos=".3 -.32 0" zaxis="0 1 0" size=".05 .03" material="thruster"/>
      <geom class="visual" type="cylinder" pos="0 0 .24" size=".06 .02" material="thruster"/>
      <geom class="visual" type="sphere" pos=".5 0 .08" size=".07" rgba=".6 .8 1 .6"/>
      <site name="thrust" pos="0 0 0" size=".02" rgba="0 0 0 0"/>

      <!-- the Panda-class arm (mjcf/panda.xml) hanging under the front of the hull -->
      <body name="link0" childclass="panda" pos=".25 0 -.2" quat="0 1 0 0">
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

  <actuator>
    <!-- site transmission: gear[0:3] force, gear[3:6] torque, both in the site's (= body) frame -->
    <motor name="surge" site="thrust" gear="1 0 0 0 0 0" ctrllimited="true" ctrlrange="-400 400"/>
    <motor name="sway"  site="thrust" gear="0 1 0 0 0 0" ctrllimited="true" ctrlrange="-400 400"/>
    <motor name="heave" site="thrust" gear="0 0 1 0 0 0" ctrllimited="true" ctrlrange="-400 400"/>
    <motor name="roll"  site="thrust" gear="0 0 0 1 0 0" ctrllimited="true" ctrlrange="-150 150"/>
    <motor name="pitch" site="thrust" gear="0 0 0 0 1 0" ctrllimited="true" ctrlrange="-150 150"/>
    <motor name="yaw"   site="thrust" gear="0 0 0 0 0 1" ctrllimited="true" ctrlrange="-150 150"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0 0 0 1 0 0 0  0 0 0 -1.5708 0 1.5708 0.7854 0.04 0.04"/>
  </keyframe>
</mujoco>
