<?xml version="1.0"?>
<robot name="hostile">
  <link name="base"/>
  <link name="link1"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="1 2"/>
  </joint>

</robot>
