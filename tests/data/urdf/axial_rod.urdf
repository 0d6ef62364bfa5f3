<?xml version="1.0"?>
<!-- A thin rod (m l^2 / 12 = 1 kg m^2) along (1, 1, 0)/sqrt(2), turning about
     its own axis through its centre of mass: a valid inertia whose diagonal
     is positive, but whose moment about the joint axis is 0, so M(q) = 0. -->
<robot name="axial_rod">
  <link name="base"/>
  <link name="rod">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.5" ixy="-0.5" ixz="0" iyy="0.5" iyz="0" izz="1"/>
    </inertial>
  </link>
  <joint name="spin" type="continuous">
    <parent link="base"/>
    <child link="rod"/>
    <axis xyz="1 1 0"/>
  </joint>
</robot>
