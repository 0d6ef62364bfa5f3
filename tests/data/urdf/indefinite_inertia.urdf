<?xml version="1.0"?>
<!-- ixx = iyy = izz = 1, ixy = -5: the diagonal is positive, but the
     principal moments are -4, 1 and 6 kg m^2 (about x+y the body would have
     negative inertia). -->
<robot name="indefinite">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="1"/>
      <inertia ixx="1" ixy="-5" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <joint name="j1" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="1 1 0"/>
  </joint>
</robot>
