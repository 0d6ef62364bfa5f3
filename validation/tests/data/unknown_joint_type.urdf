<?xml version="1.0"?>
<robot name="unknown">
  <link name="base"/>
  <link name="l1"/>
  <joint name="hinge" type="ball">
    <parent link="base"/><child link="l1"/>
  </joint>
</robot>
