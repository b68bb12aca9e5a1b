<!-- An over-actuated ROV of the BlueROV2 Heavy class with a light 4-DOF arm of the Reach
     Alpha class, written from public dimensions: frame about 0.46 x 0.58 x 0.25 m, 11 kg in
     air, eight thrusters of about 50 N forward and 40 N reverse each (T200 class): four
     horizontal ones at the corners, vectored at 45 deg, and four vertical ones.
     Vehicle frame: origin at the COM, x forward, y left, z up. The hull's mass is one box
     geom of the frame's outer size with mass 11 kg: MuJoCo's inertia-box fluid model then
     gives the drag of that box, and its buoyancy (vmsim, sim/vehicles/buoyancy.h) would be
     that of the whole box, so the configs set vehicle.buoyancy.volume (0.011 m^3: neutral)
     and vehicle.buoyancy.center (2 cm above the COM: the foam on top). The arm's links are
     boxes of the water's density (neutral, buoyancy at their COM); 0.54 kg in all.
     Thrusters: <motor> site actuators, thrust along each site's x axis (gear 1 0 0 0 0 0),
     ctrl = thrust [N]; vmsim reads the allocation matrix B from the site poses
     (`vmsim inspect mjcf/rov8_arm4.xml`). -->
<mujoco model="rov8_arm4">
  <compiler angle="degree"/>
  <option timestep="0.002" integrator="Euler" density="1000" viscosity="0.0009" gravity="0 0 -9.81"/>
  <default>
    <geom contype="0" conaffinity="0" density="1000"/>
    <joint armature="0.002" damping="0.05"/>
    <default class="visual"><geom mass="0" density="0"/></default>
    <default class="thruster">
      <site size=".012" rgba="1 .3 0 1" type="box"/>
      <motor gear="1 0 0 0 0 0" ctrllimited="true" ctrlrange="-40 50"/>
    </default>
  </default>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <headlight ambient=".35 .4 .45" diffuse=".5 .5 .5"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1=".15 .45 .65" rgb2=".02 .08 .18" width="512" height="512"/>
    <material name="frame" rgba=".15 .15 .18 1"/>
    <material name="foam" rgba=".9 .9 .92 1"/>
    <material name="tube" rgba=".6 .8 1 .5"/>
    <material name="link" rgba=".75 .75 .8 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 6" dir="0 0 -1" directional="true" diffuse=".6 .65 .7"/>
    <body name="target" mocap="true" pos=".5 0 -.2">
      <geom type="sphere" size=".02" rgba="1 .1 .1 .8" mass="0" density="0"/>
    </body>
    <body name="rov" pos="0 0 0">
      <freejoint name="rov_free"/>
      <camera name="follow" mode="trackcom" pos="1.2 -1.6 .7" xyaxes=".8 .6 0 -.2 .27 .94"/>
      <geom name="hull" type="box" size=".2285 .2875 .127" mass="11" material="frame" rgba="0 0 0 0"/>
      <geom class="visual" type="box" pos="0 0 .1" size=".21 .27 .025" material="foam"/>
      <geom class="visual" type="cylinder" pos="0 0 0" zaxis="1 0 0" size=".055 .2" material="tube"/>
      <geom class="visual" type="box" pos="0 .25 -.03" size=".2 .01 .09" material="frame"/>
      <geom class="visual" type="box" pos="0 -.25 -.03" size=".2 .01 .09" material="frame"/>
      <!-- horizontal thrusters: x axis along the thrust, 45 deg off the vehicle's x -->
      <site name="t_front_right" class="thruster" pos=".156 -.111 0" euler="0 0 45"/>
      <site name="t_front_left" class="thruster" pos=".156 .111 0" euler="0 0 -45"/>
      <site name="t_rear_right" class="thruster" pos="-.156 -.111 0" euler="0 0 -45"/>
      <site name="t_rear_left" class="thruster" pos="-.156 .111 0" euler="0 0 45"/>
      <!-- vertical thrusters: x axis up (front right, rear left) or down (front left, rear right) -->
      <site name="t_vert_front_right" class="thruster" pos=".12 -.218 .05" euler="0 -90 0"/>
      <site name="t_vert_front_left" class="thruster" pos=".12 .218 .05" euler="0 90 0"/>
      <site name="t_vert_rear_right" class="thruster" pos="-.12 -.218 .05" euler="0 90 0"/>
      <site name="t_vert_rear_left" class="thruster" pos="-.12 .218 .05" euler="0 -90 0"/>
      <!-- 4-DOF arm under the front: base yaw, shoulder and elbow pitch, wrist roll -->
      <body name="arm_base" pos=".2 0 -.1">
        <joint name="arm_yaw" type="hinge" axis="0 0 1" limited="true" range="-170 170"/>
        <geom type="box" pos="0 0 -.02" size=".02 .02 .02" material="link"/>
        <body name="arm_upper" pos="0 0 -.04">
          <joint name="arm_shoulder" type="hinge" axis="0 1 0" limited="true" range="-90 120"/>
          <geom type="box" pos=".075 0 0" size=".075 .02 .02" material="link"/>
          <body name="arm_fore" pos=".15 0 0">
            <joint name="arm_elbow" type="hinge" axis="0 1 0" limited="true" range="-150 150"/>
            <geom type="box" pos=".07 0 0" size=".07 .018 .018" material="link"/>
            <body name="arm_hand" pos=".14 0 0">
              <joint name="arm_wrist_roll" type="hinge" axis="1 0 0"/>
              <geom type="box" pos=".03 0 0" size=".03 .015 .015" material="link"/>
              <site name="ee" pos=".07 0 0" size=".01" rgba=".1 .9 .1 1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="front_right" class="thruster" site="t_front_right"/>
    <motor name="front_left" class="thruster" site="t_front_left"/>
    <motor name="rear_right" class="thruster" site="t_rear_right"/>
    <motor name="rear_left" class="thruster" site="t_rear_left"/>
    <motor name="vert_front_right" class="thruster" site="t_vert_front_right"/>
    <motor name="vert_front_left" class="thruster" site="t_vert_front_left"/>
    <motor name="vert_rear_right" class="thruster" site="t_vert_rear_right"/>
    <motor name="vert_rear_left" class="thruster" site="t_vert_rear_left"/>
  </actuator>
</mujoco>
