<!-- An underwater vehicle-manipulator system (UVMS): a 240 kg box-hull vehicle on a free joint
     carrying a 5-DOF arm, in water (MuJoCo's inertia-box fluid model: density 1000 kg/m^3,
     viscosity 0.0009 Pa s -> buoyancy and drag on every body), gravity on.
     Neutral buoyancy: every body's mass comes from one solid box geom of density 1000, so the
     inertia box the fluid model uses is that box and its buoyancy equals its weight exactly;
     visual geoms have mass 0. Thrusters: six site actuators at the vehicle origin applying a
     body-frame wrench [surge sway heave | roll pitch yaw] (N, N m), see docs/vehicles.md. -->
<mujoco model="uvms">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="Euler" density="1000" viscosity="0.0009" gravity="0 0 -9.81"/>
  <default>
    <geom contype="0" conaffinity="0" density="1000"/>
    <joint armature="0.01" damping="0.2"/>
    <default class="visual"><geom mass="0" density="0"/></default>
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

      <!-- 5-DOF arm under the front of the hull, pointing forward -->
      <body name="arm_base" pos=".4 0 -.2">
        <joint name="arm_yaw" type="hinge" axis="0 0 1"/>
        <geom type="box" pos="0 0 -.03" size=".05 .05 .03" material="joint"/>
        <body name="arm_upper" pos="0 0 -.08">
          <joint name="arm_shoulder" type="hinge" axis="0 1 0"/>
          <geom type="box" pos=".2 0 0" size=".2 .035 .035" material="link"/>
          <geom class="visual" type="cylinder" zaxis="0 1 0" size=".045 .045" material="joint"/>
          <body name="arm_fore" pos=".4 0 0">
            <joint name="arm_elbow" type="hinge" axis="0 1 0"/>
            <geom type="box" pos=".175 0 0" size=".175 .03 .03" material="link"/>
            <geom class="visual" type="cylinder" zaxis="0 1 0" size=".04 .04" material="joint"/>
            <body name="arm_wrist" pos=".35 0 0">
              <joint name="arm_wrist_pitch" type="hinge" axis="0 1 0"/>
              <geom type="box" pos=".06 0 0" size=".06 .025 .025" material="link"/>
              <geom class="visual" type="cylinder" zaxis="0 1 0" size=".035 .035" material="joint"/>
              <body name="arm_hand" pos=".12 0 0">
                <joint name="arm_wrist_roll" type="hinge" axis="1 0 0"/>
                <geom type="box" pos=".04 0 0" size=".04 .03 .03" material="joint"/>
                <geom class="visual" type="box" pos=".09 .02 0" size=".02 .006 .02" material="frame"/>
                <geom class="visual" type="box" pos=".09 -.02 0" size=".02 .006 .02" material="frame"/>
                <site name="ee" pos=".1 0 0" size=".02" rgba=".1 .9 .1 1"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <!-- site transmission: gear[0:3] force, gear[3:6] torque, both in the site's (= body) frame -->
    <motor name="surge" site="thrust" gear="1 0 0 0 0 0" ctrllimited="true" ctrlrange="-400 400"/>
    <motor name="sway"  site="thrust" gear="0 1 0 0 0 0" ctrllimited="true" ctrlrange="-400 400"/>
    <motor name="heave" site="thrust" gear="0 0 1 0 0 0" ctrllimited="true" ctrlrange="-400 400"/>
    <motor name="roll"  site="thrust" gear="0 0 0 1 0 0" ctrllimited="true" ctrlrange="-150 150"/>
    <motor name="pitch" site="thrust" gear="0 0 0 0 1 0" ctrllimited="true" ctrlrange="-150 150"/>
    <motor name="yaw"   site="thrust" gear="0 0 0 0 0 1" ctrllimited="true" ctrlrange="-150 150"/>
  </actuator>
</mujoco>
