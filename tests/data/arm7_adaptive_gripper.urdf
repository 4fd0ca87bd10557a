<?xml version="1.0" encoding="utf-8"?>
<!-- A 7-axis arm (iiwa-like numbers, written for symkin's tests) on a world mount,
     with a flange, a camera frame and an adaptive two-finger gripper whose
     finger joints mimic "finger_joint" (Robotiq-like linkage). Angles are
     written the way exporters write them: 1.5708, -1.570796, 3.14159. -->
<robot name="arm7_adaptive_gripper">
  <material name="grey"><color rgba="0.7 0.7 0.7 1"/></material>

  <link name="world"/>
  <link name="base_link">
    <inertial>
      <origin xyz="-0.1 0 0.07" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://arm7/meshes/link_0.stl"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.1" length="0.15"/></geometry>
    </collision>
  </link>
  <link name="link_1"/>
  <link name="link_2"/>
  <link name="link_3"/>
  <link name="link_4"/>
  <link name="link_5"/>
  <link name="link_6"/>
  <link name="link_7">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="flange"/>
  <link name="camera_link"/>
  <link name="gripper_base"/>
  <link name="tcp"/>
  <link name="left_outer_knuckle"/>
  <link name="left_inner_finger"/>
  <link name="left_fingertip"/>
  <link name="right_outer_knuckle"/>
  <link name="right_inner_finger"/>
  <link name="right_fingertip"/>

  <joint name="world_mount" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0.5 -0.25 0.8" rpy="0 0 3.14159"/>
  </joint>
  <joint name="joint_a1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="300" velocity="10"/>
    <safety_controller soft_lower_limit="-2.93215314335" soft_upper_limit="2.93215314335" k_position="100" k_velocity="2"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="joint_a2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0.2025" rpy="1.5708 0 3.14159"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="300" velocity="10"/>
  </joint>
  <joint name="joint_a3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0.2045 0" rpy="1.5708 0 3.14159"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="300" velocity="10"/>
  </joint>
  <joint name="joint_a4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.2155" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="300" velocity="10"/>
  </joint>
  <joint name="joint_a5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0.1845 0" rpy="-1.570796 3.14159 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="300" velocity="10"/>
  </joint>
  <joint name="joint_a6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0.2155" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="300" velocity="10"/>
  </joint>
  <joint name="joint_a7" type="revolute">
    <parent link="link_6"/>
    <child link="link_7"/>
    <origin xyz="0 0.081 0" rpy="-1.570796 3.14159 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05432619099" upper="3.05432619099" effort="300" velocity="10"/>
  </joint>
  <joint name="joint_flange" type="fixed">
    <parent link="link_7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="link_7"/>
    <child link="camera_link"/>
    <origin xyz="0.0625 0 0.02" rpy="0 -1.5708 0"/>
  </joint>
  <joint name="gripper_mount" type="fixed">
    <parent link="flange"/>
    <child link="gripper_base"/>
    <origin xyz="0 0 0.011" rpy="0 0 0.7853981633974483"/>
  </joint>
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_base"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.1493" rpy="0 0 0"/>
  </joint>

  <!-- the gripper: finger_joint drives both fingers -->
  <joint name="finger_joint" type="revolute">
    <parent link="gripper_base"/>
    <child link="left_outer_knuckle"/>
    <origin xyz="0 -0.0306011 0.054904" rpy="0 0 3.14159"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" effort="1000" velocity="2.0"/>
  </joint>
  <joint name="left_inner_finger_joint" type="revolute">
    <parent link="left_outer_knuckle"/>
    <child link="left_inner_finger"/>
    <origin xyz="0 0.0376 0.043" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8757" upper="0" effort="1000" velocity="2.0"/>
    <mimic joint="finger_joint" multiplier="-1" offset="0"/>
  </joint>
  <joint name="left_pad_joint" type="fixed">
    <parent link="left_inner_finger"/>
    <child link="left_fingertip"/>
    <origin xyz="0 -0.0189 0.0352" rpy="0 0 0"/>
  </joint>
  <joint name="right_outer_knuckle_joint" type="revolute">
    <parent link="gripper_base"/>
    <child link="right_outer_knuckle"/>
    <origin xyz="0 0.0306011 0.054904" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.81" effort="1000" velocity="2.0"/>
    <mimic joint="finger_joint" multiplier="1" offset="0"/>
  </joint>
  <joint name="right_inner_finger_joint" type="revolute">
    <parent link="right_outer_knuckle"/>
    <child link="right_inner_finger"/>
    <origin xyz="0 0.0376 0.043" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8757" upper="0" effort="1000" velocity="2.0"/>
    <mimic joint="finger_joint" multiplier="-1" offset="0.05"/>
  </joint>
  <joint name="right_pad_joint" type="fixed">
    <parent link="right_inner_finger"/>
    <child link="right_fingertip"/>
    <origin xyz="0 -0.0189 0.0352" rpy="0 0 0"/>
  </joint>

  <transmission name="a1_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint_a1"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="a1_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <gazebo reference="link_7"><material>Gazebo/Grey</material></gazebo>
</robot>
