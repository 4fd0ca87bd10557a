<?xml version="1.0"?>
<robot name="hostile">
  <link name="base"/>
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="a"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <mimic joint="j1"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="b"/>
    <child link="c"/>
    <mimic joint="j2"/>
  </joint>

</robot>
