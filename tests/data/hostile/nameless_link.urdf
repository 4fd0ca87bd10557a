<?xml version="1.0"?>
<robot name="hostile">
  <link name="base"/>
  <link/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
  </joint>

</robot>
