<?xml version="1.0"?>
<robot name="hostile">
  <link name="base"/>
  <link name="a"/>
  <joint name="j1" type="floating">
    <parent link="base"/>
    <child link="a"/>
  </joint>

</robot>
