<?xml version="1.0"?>
<!-- A small 3-DOF arm as a URDF (no sites, no meshes): a base yaw joint, a shoulder and an
     elbow pitch joint, and a fixed tool link "tool0" 0.1 m beyond the wrist. vmsim loads it
     through MuJoCo's URDF reader with fixed links kept as bodies, so tool0 can be the end
     effector (model.body: tool0). Lengths m, masses kg, angles rad. -->
<robot name="arm3">
  <link name="base_link">
    <inertial><mass value="2.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="turret">
    <inertial><origin xyz="0 0 0.1"/><mass value="1.5"/><inertia ixx="0.006" iyy="0.006" izz="0.003" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.175 0 0"/><mass value="1.2"/><inertia ixx="0.001" iyy="0.013" izz="0.013" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="forearm">
    <inertial><origin xyz="0.15 0 0"/><mass value="0.8"/><inertia ixx="0.0005" iyy="0.006" izz="0.006" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="tool0"/>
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
