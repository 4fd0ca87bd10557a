<?xml version="1.0"?>
<!-- Six revolute joints placed by 4-decimal xyz and rpy (issue 24.3: deriving its singularities ran past 244 s CPU, 832 MB). -->
<robot name="decimal6">
  <link name="l0"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <link name="l5"/>
  <link name="l6"/>
  <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><origin xyz="0.1229 0.2418 0.2952" rpy="1.3274 0.7197 1.2670"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="-0.4710 -0.0344 0.4434" rpy="0.4469 1.2027 -1.1604"/><axis xyz="0 0 1"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="-0.0309 -0.2534 0.0438" rpy="0.2218 -1.4607 -0.8498"/><axis xyz="0 0 1"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="-0.2205 0.4163 0.2657" rpy="-1.0212 0.8914 -1.0837"/><axis xyz="0 0 1"/></joint>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0.1175 -0.3733 -0.4982" rpy="1.1142 -0.8716 -0.8536"/><axis xyz="0 0 1"/></joint>
  <joint name="j6" type="revolute"><parent link="l5"/><child link="l6"/><origin xyz="0.4824 0.3724 -0.2107" rpy="1.3844 0.1177 0.5335"/><axis xyz="0 0 1"/></joint>
</robot>
