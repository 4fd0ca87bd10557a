<?xml version="1.0"?>
<robot name="hostile">
  <link name="base"/>
  <link name="link1"/>
  <joint type="revolute">
    <parent link="base"/>
    <child link="link1"/>
  </joint>

</robot>
