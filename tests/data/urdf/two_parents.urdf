<?xml version="1.0"?>
<!-- Link 'tip' is the child of two joints: a kinematic loop, not a tree. -->
<robot name="two_parents">
  <link name="base"/>
  <link name="left">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="right">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="tip">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="j_left" type="continuous">
    <parent link="base"/><child link="left"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="j_right" type="continuous">
    <parent link="base"/><child link="right"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="left_tip" type="continuous">
    <parent link="left"/><child link="tip"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="right_tip" type="continuous">
    <parent link="right"/><child link="tip"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
  </joint>
</robot>
