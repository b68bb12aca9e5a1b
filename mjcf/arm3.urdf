<?xml version="1.0"?>
<!-- A small 3-DOF arm as a URDF (no sites, no meshes; coloured visual shapes that do not collide):
     a base yaw joint, a shoulder and an elbow pitch joint, and a fixed tool link "tool0" 0.3 m
     beyond the elbow. vmsim loads it through MuJoCo's URDF reader with fixed links kept as bodies,
     so tool0 can be the end effector (model.body: tool0). Lengths m, masses kg, angles rad. -->
<robot name="arm3"><mujoco><compiler discardvisual="false"/></mujoco><material name="graphite"><color rgba="0.25 0.27 0.3 1"/></material><material name="orange"><color rgba="0.95 0.5 0.1 1"/></material>
  <link name="base_link">
    <inertial><mass value="2.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial><visual><origin xyz="0 0 0.025"/><geometry><cylinder radius="0.08" length="0.05"/></geometry><material name="graphite"/></visual>
  </link>
  <link name="turret">
    <inertial><origin xyz="0 0 0.1"/><mass value="1.5"/><inertia ixx="0.006" iyy="0.006" izz="0.003" ixy="0" ixz="0" iyz="0"/></inertial><visual><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.05" length="0.2"/></geometry><material name="graphite"/></visual>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.175 0 0"/><mass value="1.2"/><inertia ixx="0.001" iyy="0.013" izz="0.013" ixy="0" ixz="0" iyz="0"/></inertial><visual><origin xyz="0.175 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.035" length="0.35"/></geometry><material name="orange"/></visual>
  </link>
  <link name="forearm">
    <inertial><origin xyz="0.15 0 0"/><mass value="0.8"/><inertia ixx="0.0005" iyy="0.006" izz="0.006" ixy="0" ixz="0" iyz="0"/></inertial><visual><origin xyz="0.15 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.03" length="0.3"/></geometry><material name="orange"/></visual>
  </link>
  <link name="tool0"><visual><origin xyz="0 0 0"/><geometry><sphere radius="0.025"/></geometry><material name="tool_blue"><color rgba="0.15 0.45 0.9 1"/></material></visual></link>
  <joint name="yaw" type="revolute">
    <parent link="base_link"/><child link="turret"/><origin xyz="0 0 0.05"/><axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="40" velocity="2"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/><child link="upper_arm"/><origin xyz="0 0 0.2"/><axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="2.0" effort="40" velocity="2"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/><origin xyz="0.35 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.6" upper="2.6" effort="20" velocity="2"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="forearm"/><child link="tool0"/><origin xyz="0.3 0 0"/>
  </joint>
</robot>
