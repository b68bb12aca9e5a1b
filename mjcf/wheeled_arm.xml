<!-- A differential-drive mobile manipulator: a chassis on a free joint with two driven wheels
     (hinge joints, r = 0.1 m, track b = 0.48 m, condim 6 contacts with friction on the floor),
     a frictionless caster ball at the rear (condim 1; it carries the load with the wheels, the
     chassis' centre of mass lies behind the axle) and one at the front 5 mm above the floor
     (it only catches forward pitching), and a 4-DOF arm on top.
     Chassis frame C: origin at the axle midpoint (0.1 m above the floor), x forward, z up.
     Wheel drives: <velocity> actuators, ctrl = wheel speed [rad/s], torque = kv (ctrl - qdot),
     kv = 5 N m s/rad, clipped to +-5 N m. Positive wheel speed drives forward. -->
<mujoco model="wheeled_arm">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="Euler" gravity="0 0 -9.81"/>
  <default>
    <geom contype="0" conaffinity="0" density="500"/>
    <joint armature="0.01" damping="0.1"/>
  </default>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1=".6 .7 .8" rgb2=".2 .25 .3" width="512" height="512"/>
    <texture name="grid" type="2d" builtin="checker" rgb1=".2 .3 .4" rgb2=".1 .15 .2" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="12 12" reflectance=".1"/>
    <material name="chassis" rgba=".15 .45 .8 1"/>
    <material name="tyre" rgba=".08 .08 .08 1"/>
    <material name="hub" rgba=".7 .7 .7 1"/>
    <material name="link" rgba=".85 .55 .15 1"/>
    <material name="joint" rgba=".25 .25 .3 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1" directional="true"/>
    <light pos="3 -3 3" dir="-1 1 -1" diffuse=".3 .3 .3" castshadow="false"/>
    <geom name="floor" type="plane" size="12 12 .1" material="grid" contype="1" conaffinity="1" condim="1" friction="1 0.005 0.0001"/>
    <!-- floor condim 1: MuJoCo takes the larger condim and friction of the two geoms, so the
         wheels (condim 6) get friction and the casters (condim 1) slide frictionless -->
    <camera name="overview" pos="2.5 -5.5 3.5" xyaxes="0.91 0.41 0 -0.26 0.57 0.78"/>
    <body name="target" mocap="true" pos="0.6 0 0.5">
      <geom type="sphere" size=".03" rgba="1 0.1 0.1 0.8" contype="0" conaffinity="0" mass="0" density="0"/>
    </body>

    <body name="chassis" pos="0 0 0.1">
      <freejoint name="chassis_free"/>
      <camera name="follow" mode="trackcom" pos="1.5 -2.5 1.5" xyaxes="0.86 0.51 0 -0.28 0.48 0.83"/>
      <geom name="chassis" type="box" pos="-.06 0 .06" size=".3 .19 .05" mass="15" material="chassis"/>
      <geom name="caster_front" type="sphere" pos=".25 0 -.055" size=".04" mass=".2" material="hub"
            contype="1" conaffinity="1" condim="1" friction="0 0 0"/>
      <geom name="caster_rear" type="sphere" pos="-.25 0 -.06" size=".04" mass=".2" material="hub"
            contype="1" conaffinity="1" condim="1" friction="0 0 0"/>
      <body name="wheel_left" pos="0 .24 0">
        <joint name="wheel_left" type="hinge" axis="0 1 0" damping="0.01"/>
        <geom name="wheel_left" type="cylinder" zaxis="0 1 0" size=".1 .025" mass="1" material="tyre"
              contype="1" conaffinity="1" condim="6" friction="1.2 0.005 0.0001"/>
        <geom type="box" size=".06 .027 .01" mass="0" material="hub"/>
      </body>
      <body name="wheel_right" pos="0 -.24 0">
        <joint name="wheel_right" type="hinge" axis="0 1 0" damping="0.01"/>
        <geom name="wheel_right" type="cylinder" zaxis="0 1 0" size=".1 .025" mass="1" material="tyre"
              contype="1" conaffinity="1" condim="6" friction="1.2 0.005 0.0001"/>
        <geom type="box" size=".06 .027 .01" mass="0" material="hub"/>
      </body>

      <!-- 4-DOF arm on the chassis top, 0.1 m ahead of the axle -->
      <body name="arm_base" pos=".1 0 .11">
        <joint name="arm_yaw" type="hinge" axis="0 0 1"/>
        <geom type="cylinder" pos="0 0 .03" size=".05 .03" material="joint"/>
        <body name="arm_upper" pos="0 0 .08">
          <joint name="arm_shoulder" type="hinge" axis="0 1 0"/>
          <geom type="sphere" size=".04" material="joint"/>
          <geom type="capsule" fromto="0 0 0 0 0 .35" size=".025" material="link"/>
          <body name="arm_fore" pos="0 0 .35">
            <joint name="arm_elbow" type="hinge" axis="0 1 0"/>
            <geom type="sphere" size=".035" material="joint"/>
            <geom type="capsule" fromto="0 0 0 0 0 .3" size=".022" material="link"/>
            <body name="arm_hand" pos="0 0 .3">
              <joint name="arm_wrist" type="hinge" axis="0 1 0"/>
              <geom type="sphere" size=".03" material="joint"/>
              <geom type="capsule" fromto="0 0 0 0 0 .1" size=".02" material="link"/>
              <site name="ee" pos="0 0 .12" size=".02" rgba=".1 .9 .1 1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <velocity name="wheel_left_motor" joint="wheel_left" kv="5" ctrllimited="true" ctrlrange="-40 40"
              forcelimited="true" forcerange="-5 5"/>
    <velocity name="wheel_right_motor" joint="wheel_right" kv="5" ctrllimited="true" ctrlrange="-40 40"
              forcelimited="true" forcerange="-5 5"/>
  </actuator>
</mujoco>
