<?xml version="1.0"?>
<!-- expect: refused origin rpy = '90 0 0': 90 is larger than 2\*pi in magnitude, which looks like degrees -->
<!-- rpy in degrees was read as 90 rad (issue 24.9) -->
<robot name="degrees">
  <link name="base"/><link name="l1"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="90 0 0"/><axis xyz="0 0 1"/></joint>
</robot>
