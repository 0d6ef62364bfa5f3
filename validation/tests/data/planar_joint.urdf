<?xml version="1.0"?>
<robot name="planar">
  <link name="base"/>
  <link name="slider"/>
  <joint name="table" type="planar">
    <parent link="base"/><child link="slider"/><axis xyz="0 0 1"/>
  </joint>
</robot>
