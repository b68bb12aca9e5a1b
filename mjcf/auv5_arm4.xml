<!-- An under-actuated AUV of the Girona 500 class with a 4-DOF arm, written from public
     dimensions: about 1.5 x 1.0 x 1.0 m, 140 kg, three hulls (two buoyant upper ones and the
     lower one with the batteries), five thrusters: two surge (rear, left and right: surge and
     yaw), one sway (mid-body) and two heave (fore and aft: heave and pitch). No thruster can
     roll it: roll (and, with vehicle.dofs, pitch) is left to the hydrostatics, the center of
     buoyancy lying above the COM (vehicle.buoyancy.center in the configs).
     Vehicle frame: origin at the COM, x forward, y left, z up. The mass is one box geom of
     1.5 x 0.6 x 0.5 m (the hulls' envelope, for the inertia and the drag) with mass 140 kg;
     the configs set vehicle.buoyancy.volume (0.14 m^3: neutral). The arm's links are boxes of
     the water's density (neutral). Thrusters: <motor> site actuators along each site's x
     axis, +-60 N; `vmsim inspect mjcf/auv5_arm4.xml` prints B. -->
<mujoco model="auv5_arm4">
  <compiler angle="degree"/>
  <option timestep="0.002" integrator="Euler" density="1000" viscosity="0.0009" gravity="0 0 -9.81"/>
  <default>
    <geom contype="0" conaffinity="0" density="1000"/>
    <joint armature="0.01" damping="0.2"/>
    <default class="visual"><geom mass="0" density="0"/></default>
    <default class="thruster">
      <site size=".02" rgba="1 .3 0 1" type="box"/>
      <motor gear="1 0 0 0 0 0" ctrllimited="true" ctrlrange="-60 60"/>
    </default>
  </default>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <headlight ambient=".35 .4 .45" diffuse=".5 .5 .5"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1=".15 .45 .65" rgb2=".02 .08 .18" width="512" height="512"/>
    <material name="upper" rgba=".95 .6 .1 1"/>
    <material name="lower" rgba=".3 .3 .35 1"/>
    <material name="link" rgba=".75 .75 .8 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 6" dir="0 0 -1" directional="true" diffuse=".6 .65 .7"/>
    <body name="target" mocap="true" pos="1 0 -.6">
      <geom type="sphere" size=".03" rgba="1 .1 .1 .8" mass="0" density="0"/>
    </body>
    <body name="auv" pos="0 0 0">
      <freejoint name="auv_free"/>
      <camera name="follow" mode="trackcom" pos="3 -4 1.5" xyaxes=".8 .6 0 -.2 .27 .94"/>
      <geom name="envelope" type="box" size=".75 .3 .25" mass="140" rgba="0 0 0 0"/>
      <geom class="visual" type="capsule" fromto="-.7 .25 .2 .7 .25 .2" size=".15" material="upper"/>
      <geom class="visual" type="capsule" fromto="-.7 -.25 .2 .7 -.25 .2" size=".15" material="upper"/>
      <geom class="visual" type="capsule" fromto="-.7 0 -.25 .7 0 -.25" size=".15" material="lower"/>
      <site name="t_surge_left" class="thruster" pos="-.65 .35 0"/>
      <site name="t_surge_right" class="thruster" pos="-.65 -.35 0"/>
      <site name="t_sway" class="thruster" pos="0 0 0" euler="0 0 90"/>
      <site name="t_heave_fore" class="thruster" pos=".5 0 0" euler="0 -90 0"/>
      <site name="t_heave_aft" class="thruster" pos="-.5 0 0" euler="0 -90 0"/>
      <!-- 4-DOF arm under the bow: base yaw, shoulder and elbow pitch, wrist roll -->
      <body name="arm_base" pos=".6 0 -.4">
        <joint name="arm_yaw" type="hinge" axis="0 0 1" limited="true" range="-120 120"/>
        <geom type="box" pos="0 0 -.03" size=".04 .04 .03" material="link"/>
        <body name="arm_upper" pos="0 0 -.06">
          <joint name="arm_shoulder" type="hinge" axis="0 1 0" limited="true" range="-90 120"/>
          <geom type="box" pos=".15 0 0" size=".15 .03 .03" material="link"/>
          <body name="arm_fore" pos=".3 0 0">
            <joint name="arm_elbow" type="hinge" axis="0 1 0" limited="true" range="-150 150"/>
            <geom type="box" pos=".14 0 0" size=".14 .025 .025" material="link"/>
            <body name="arm_hand" pos=".28 0 0">
              <joint name="arm_wrist_roll" type="hinge" axis="1 0 0"/>
              <geom type="box" pos=".05 0 0" size=".05 .02 .02" material="link"/>
              <site name="ee" pos=".11 0 0" size=".015" rgba=".1 .9 .1 1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="surge_left" class="thruster" site="t_surge_left"/>
    <motor name="surge_right" class="thruster" site="t_surge_right"/>
    <motor name="sway" class="thruster" site="t_sway"/>
    <motor name="heave_fore" class="thruster" site="t_heave_fore"/>
    <motor name="heave_aft" class="thruster" site="t_heave_aft"/>
  </actuator>
</mujoco>
