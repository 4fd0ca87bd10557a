<?xml version="1.0"?>
<robot name="hostile">
  <link name="base"/>
  <link name="link1"/>
  <link name="c"/>
  <link name="d"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
  </joint>
  <joint name="jc" type="fixed">
    <parent link="c"/>
    <child link="d"/>
  </joint>
  <joint name="jd" type="fixed">
    <parent link="d"/>
    <child link="c"/>
  </joint>

</robot>
