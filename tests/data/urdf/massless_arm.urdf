<?xml version="1.0"?>
<!-- A valid URDF whose only moving link has no <inertial>: M(q) = 0. -->
<robot name="massless_arm">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
