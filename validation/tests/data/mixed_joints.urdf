<?xml version="1.0"?>
<!-- Test robot exercising what the bundled robots do not: prismatic joints,
     general joint axes, rotated inertial frames with products of inertia,
     and a massive link merged through a rotated fixed joint. -->
<robot name="mixed_joints">
  <link name="base">
    <inertial><origin xyz="0 0 0.05"/><mass value="10"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="column">
    <inertial><origin xyz="0.01 -0.02 0.2" rpy="0.1 0.2 0.3"/><mass value="3.0"/>
      <inertia ixx="0.05" ixy="0.002" ixz="-0.001" iyy="0.04" iyz="0.003" izz="0.02"/></inertial>
  </link>
  <link name="turret">
    <inertial><origin xyz="0.05 0.01 0.03" rpy="-0.4 0.1 0.7"/><mass value="2.0"/>
      <inertia ixx="0.01" ixy="-0.001" ixz="0.0005" iyy="0.012" iyz="0.001" izz="0.008"/></inertial>
  </link>
  <link name="shoulder_block">
    <inertial><origin xyz="0.02 0 0.01" rpy="0.3 -0.2 0.1"/><mass value="0.7"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0" iyy="0.003" iyz="0.0002" izz="0.0025"/></inertial>
  </link>
  <link name="arm">
    <inertial><origin xyz="0.2 0.01 -0.01" rpy="0.05 0.1 -0.2"/><mass value="1.5"/>
      <inertia ixx="0.003" ixy="0.0002" ixz="-0.0001" iyy="0.02" iyz="0.0003" izz="0.021"/></inertial>
  </link>
  <link name="slide">
    <inertial><origin xyz="0.1 0 0" rpy="0 0 0.2"/><mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial>
  </link>
  <link name="gripper"/>
  <joint name="lift" type="prismatic">
    <parent link="base"/><child link="column"/>
    <origin xyz="0.1 0 0.1" rpy="0 0 0.2"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.5" effort="500" velocity="0.5"/>
    <dynamics damping="5.0"/>
  </joint>
  <joint name="yaw" type="continuous">
    <parent link="column"/><child link="turret"/>
    <origin xyz="0 0 0.4" rpy="0.05 -0.03 0.1"/><axis xyz="0.1 0.2 0.97"/>
  </joint>
  <joint name="block_mount" type="fixed">
    <parent link="turret"/><child link="shoulder_block"/>
    <origin xyz="0.08 0.02 0.05" rpy="0.3 0.5 -0.2"/>
  </joint>
  <joint name="pitch" type="revolute">
    <parent link="shoulder_block"/><child link="arm"/>
    <origin xyz="0.03 0 0.02" rpy="1.2 0 0.4"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="100" velocity="2"/>
  </joint>
  <joint name="telescope" type="prismatic">
    <parent link="arm"/><child link="slide"/>
    <origin xyz="0.35 0 0" rpy="0 0.1 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.2" effort="50" velocity="0.3"/>
  </joint>
  <joint name="gripper_mount" type="fixed">
    <parent link="slide"/><child link="gripper"/>
    <origin xyz="0.15 0.01 0" rpy="0 0 0.3"/>
  </joint>
</robot>
