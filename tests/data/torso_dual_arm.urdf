<?xml version="1.0"?>
<!-- A mobile torso with a telescoping lift (the upper stage mimics the lower,
     multiplier 0.5), two 4-axis arms and parallel-jaw grippers whose second
     finger mimics the first (prismatic, multiplier 1, offset 0.002).
     Written for symkin's tests; joints are listed out of order on purpose,
     axes point along -y and -z, angles are decimal (1.5708, -1.570796, 3.14159). -->
<robot name="torso_dual_arm">
  <link name="base_footprint"/>
  <link name="base_link"><visual><geometry><box size="0.5 0.4 0.3"/></geometry></visual></link>
  <link name="torso_lower"/>
  <link name="torso_upper"/>
  <link name="l_shoulder"/><link name="l_upper_arm"/><link name="l_forearm"/><link name="l_wrist"/>
  <link name="l_palm"/><link name="l_finger"/><link name="l_finger_mirror"/><link name="l_tool"/>
  <link name="r_shoulder"/><link name="r_upper_arm"/><link name="r_forearm"/><link name="r_wrist"/>
  <link name="r_palm"/><link name="r_finger"/><link name="r_finger_mirror"/><link name="r_tool"/>
  <link name="head_link"/>

  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/><child link="l_forearm"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
  <joint name="torso_lift" type="prismatic">
    <parent link="base_link"/><child link="torso_lower"/>
    <origin xyz="-0.05 0 0.35" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.4" effort="1000" velocity="0.1"/>
  </joint>
  <joint name="torso_lift_upper" type="prismatic">
    <parent link="torso_lower"/><child link="torso_upper"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.2" effort="1000" velocity="0.05"/>
    <mimic joint="torso_lift" multiplier="0.5"/>
  </joint>
  <joint name="head_mount" type="fixed">
    <parent link="torso_upper"/><child link="head_link"/>
    <origin xyz="0 0 0.45" rpy="0 0.3 0"/>
  </joint>
  <joint name="l_shoulder_pan" type="continuous">
    <parent link="torso_upper"/><child link="l_shoulder"/>
    <origin xyz="0 0.22 0.3" rpy="0 0 1.5708"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="l_shoulder_lift" type="revolute">
    <parent link="l_shoulder"/><child link="l_upper_arm"/>
    <origin xyz="0.1 0 0" rpy="1.5708 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="50" velocity="3"/>
  </joint>
  <joint name="l_wrist_roll" type="continuous">
    <parent link="l_forearm"/><child link="l_wrist"/>
    <origin xyz="0.25 0 0" rpy="-1.570796 0 0"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="l_palm_joint" type="fixed">
    <parent link="l_wrist"/><child link="l_palm"/>
    <origin xyz="0.08 0 0" rpy="3.14159 0 -1.570796"/>
  </joint>
  <joint name="l_gripper" type="prismatic">
    <parent link="l_palm"/><child link="l_finger"/>
    <origin xyz="0 0.01 0.06" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
  </joint>
  <joint name="l_gripper_mirror" type="prismatic">
    <parent link="l_palm"/><child link="l_finger_mirror"/>
    <origin xyz="0 -0.01 0.06" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
    <mimic joint="l_gripper" multiplier="1" offset="0.002"/>
  </joint>
  <joint name="l_tool_joint" type="fixed">
    <parent link="l_palm"/><child link="l_tool"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>

  <joint name="r_shoulder_pan" type="continuous">
    <parent link="torso_upper"/><child link="r_shoulder"/>
    <origin xyz="0 -0.22 0.3" rpy="0 0 -1.5708"/><axis xyz="0 0 -1"/>
  </joint>
  <joint name="r_shoulder_lift" type="revolute">
    <parent link="r_shoulder"/><child link="r_upper_arm"/>
    <origin xyz="0.1 0 0" rpy="-1.5708 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="50" velocity="3"/>
  </joint>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
  </joint>
  <joint name="r_wrist_roll" type="continuous">
    <parent link="r_forearm"/><child link="r_wrist"/>
    <origin xyz="0.25 0 0" rpy="1.570796 0 0"/><axis xyz="-1 0 0"/>
  </joint>
  <joint name="r_palm_joint" type="fixed">
    <parent link="r_wrist"/><child link="r_palm"/>
    <origin xyz="0.08 0 0" rpy="3.14159 0 1.570796"/>
  </joint>
  <joint name="r_gripper" type="prismatic">
    <parent link="r_palm"/><child link="r_finger"/>
    <origin xyz="0 0.01 0.06" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
  </joint>
  <joint name="r_gripper_mirror" type="prismatic">
    <parent link="r_palm"/><child link="r_finger_mirror"/>
    <origin xyz="0 -0.01 0.06" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/>
    <mimic joint="r_gripper" multiplier="1" offset="0.002"/>
  </joint>
  <joint name="r_tool_joint" type="fixed">
    <parent link="r_palm"/><child link="r_tool"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
</robot>
