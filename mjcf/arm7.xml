<mujoco model="arm7">
  <compiler angle="radian"/>
  <default><geom contype="0" conaffinity="0"/></default>
  <option timestep="0.002" integrator="Euler"/>
  <visual><global offwidth="1280" offheight="720"/><quality shadowsize="2048"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".2 .3 .4" rgb2=".1 .15 .2" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance=".1"/>
    <material name="link" rgba=".85 .55 .15 1"/>
    <material name="joint" rgba=".25 .25 .3 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" pos="0 0 -0.06" size="4 4 .05" material="grid" contype="0" conaffinity="0"/>
    <geom name="pedestal" type="cylinder" pos="0 0 -0.04" size=".08 .02" material="joint" contype="0" conaffinity="0"/>
    <camera name="overview" pos="2.2 -2.2 1.8" xyaxes="1 1 0 -0.35 0.35 0.87"/>
    <body name="target" mocap="true" pos="0 0 0">
      <geom type="sphere" size=".025" rgba="1 0.1 0.1 0.8" contype="0" conaffinity="0"/>
    </body>
    <body name="link1" pos="0 0 0">
      <joint name="a1" type="hinge" axis="0 0 1" armature="0.01" damping="0.1" limited="true" range="-2.9670597283903604 2.9670597283903604"/>
      <geom type="sphere" size="0.041999999999999996" material="joint" density="1000"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.34" size="0.03" material="link" density="1000"/>
      <body name="link2" pos="0 0 0.34" quat="0.7071067811865476 -0.7071067811865475 0 0">
        <joint name="a2" type="hinge" axis="0 0 1" armature="0.01" damping="0.1" limited="true" range="-2.0943951023931953 2.0943951023931953"/>
        <geom type="sphere" size="0.041999999999999996" material="joint" density="1000"/>
        <body name="link3" pos="0 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
          <joint name="a3" type="hinge" axis="0 0 1" armature="0.01" damping="0.1" limited="true" range="-2.9670597283903604 2.9670597283903604"/>
          <geom type="sphere" size="0.041999999999999996" material="joint" density="1000"/>
          <geom type="capsule" fromto="0 0 0 0 0 0.4" size="0.03" material="link" density="1000"/>
          <body name="link4" pos="0 0 0.4" quat="0.7071067811865476 0.7071067811865475 0 0">
            <joint name="a4" type="hinge" axis="0 0 1" armature="0.01" damping="0.1" limited="true" range="-2.0943951023931953 2.0943951023931953"/>
            <geom type="sphere" size="0.041999999999999996" material="joint" density="1000"/>
            <body name="link5" pos="0 0 0" quat="0.7071067811865476 -0.7071067811865475 0 0">
              <joint name="a5" type="hinge" axis="0 0 1" armature="0.01" damping="0.1" limited="true" range="-2.9670597283903604 2.9670597283903604"/>
              <geom type="sphere" size="0.041999999999999996" material="joint" density="1000"/>
              <geom type="capsule" fromto="0 0 0 0 0 0.4" size="0.03" material="link" density="1000"/>
              <body name="link6" pos="0 0 0.4" quat="0.7071067811865476 -0.7071067811865475 0 0">
                <joint name="a6" type="hinge" axis="0 0 1" armature="0.01" damping="0.1" limited="true" range="-2.0943951023931953 2.0943951023931953"/>
                <geom type="sphere" size="0.041999999999999996" material="joint" density="1000"/>
                <body name="link7" pos="0 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
                  <joint name="a7" type="hinge" axis="0 0 1" armature="0.01" damping="0.1" limited="true" range="-3.0543261909900767 3.0543261909900767"/>
                  <geom type="sphere" size="0.041999999999999996" material="joint" density="1000"/>
                  <geom type="capsule" fromto="0 0 0 0 0 0.126" size="0.03" material="link" density="1000"/>
                  <site name="ee" pos="0 0 0.126" quat="1 0 0 0" size=".02" rgba="0.1 0.9 0.1 1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
