<?xml version="1.0"?>
<!-- A 2-link arm moving in the vertical x-z plane (joint axes along y, gravity
     along -z acts in the plane). Link 1: 0.5 m, 2 kg; link 2: 0.4 m, 1.5 kg;
     centres of mass at mid-length, uniform-rod inertias m l^2 / 12 about the
     centre of mass. Joint 2 is continuous; a 0.3 kg tool is fixed at the tip
     (merged into link 2 by the fixed joint). -->
<robot name="planar_2link">
  <link name="base"/>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.041666666666666664" iyz="0" izz="0.041666666666666664"/>
    </inertial>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <link name="tool">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
    <dynamics damping="0.1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="30" velocity="3"/>
    <dynamics damping="0.1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
  </joint>
</robot>
