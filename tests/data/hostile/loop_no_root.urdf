<?xml version="1.0"?>
<robot name="hostile">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="ja" type="revolute">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="jb" type="revolute">
    <parent link="b"/>
    <child link="c"/>
  </joint>
  <joint name="jc" type="revolute">
    <parent link="c"/>
    <child link="a"/>
  </joint>

</robot>
