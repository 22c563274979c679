<?xml version="1.0"?>
<!--
  freefloat model: planar space robot (SR) alone (thesis III.1): base, momentum wheel and a 4-link
  arm with links along x at q = 0, all joint axes along z. Root link sr_base; load with a planar
  root (x, y, yaw in the world frame): q = [x y psi, sr_wheel, sr_joint1 .. sr_joint4]
  = [x y psi theta_MW theta_1 .. theta_4], nv = 3 + 5 = 8. Thrusters (III.6-III.10) are not in this file.
  Identical to the SR part of models/planar_testbed.urdf.
  Units SI. Every value and its source (or EST = our estimate): docs/models.md.
-->
<robot name="space_robot_planar" xmlns:freefloat="urn:freefloat">

  <!-- ==== Space robot (identical to the SR part of models/planar_testbed.urdf) ==== -->
  <!-- planar SR base: box 0.26 x 0.22 x 0.08 m, 2.5 kg incl. the first MX-28, electronics and the wheel motor (EST). Frame b at the centre of its bottom face (the sensor interface). -->
  <link name="sr_base">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.011417" ixy="0" ixz="0" iyy="0.015417" iyz="0" izz="0.024167"/>
    </inertial>
  </link>
  <!-- momentum wheel at the centre of the body; written before the arm so that it comes first in q -->
  <joint name="sr_wheel" type="continuous">
    <parent link="sr_base"/>
    <child link="sr_wheel_link"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.4" velocity="170"/>
    <dynamics damping="0.0001" friction="0.002"/>
    <freefloat:rotor inertia="1.2e-5" gear_ratio="4.3"/>
  </joint>
  <link name="sr_wheel_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0003675" ixy="0" ixz="0" iyy="0.0003675" iyz="0" izz="0.00072"/>
    </inertial>
  </link>
  <!-- 4-link planar arm, Dynamixel MX-28AT-class joints; links along +x at q = 0 -->
  <joint name="sr_joint1" type="revolute">
    <parent link="sr_base"/>
    <child link="sr_link1"/>
    <origin xyz="0.13 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179939" upper="2.6179939" effort="2.5" velocity="5.76"/>
    <dynamics damping="0.01" friction="0.02"/>
    <freefloat:rotor inertia="1e-7" gear_ratio="193"/>
  </joint>
  <link name="sr_link1">
    <inertial>
      <origin xyz="0.120472 0 0" rpy="0 0 0"/>
      <mass value="0.127"/>
      <inertia ixx="2.4552e-5" ixy="0" ixz="0" iyy="0.00029045" iyz="0" izz="0.0002955"/>
    </inertial>
  </link>
  <joint name="sr_joint2" type="revolute">
    <parent link="sr_link1"/>
    <child link="sr_link2"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179939" upper="2.6179939" effort="2.5" velocity="5.76"/>
    <dynamics damping="0.01" friction="0.02"/>
    <freefloat:rotor inertia="1e-7" gear_ratio="193"/>
  </joint>
  <link name="sr_link2">
    <inertial>
      <origin xyz="0.120472 0 0" rpy="0 0 0"/>
      <mass value="0.127"/>
      <inertia ixx="2.4552e-5" ixy="0" ixz="0" iyy="0.00029045" iyz="0" izz="0.0002955"/>
    </inertial>
  </link>
  <joint name="sr_joint3" type="revolute">
    <parent link="sr_link2"/>
    <child link="sr_link3"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179939" upper="2.6179939" effort="2.5" velocity="5.76"/>
    <dynamics damping="0.01" friction="0.02"/>
    <freefloat:rotor inertia="1e-7" gear_ratio="193"/>
  </joint>
  <link name="sr_link3">
    <inertial>
      <origin xyz="0.096378 0 0" rpy="0 0 0"/>
      <mass value="0.127"/>
      <inertia ixx="2.4552e-5" ixy="0" ixz="0" iyy="0.00019532" iyz="0" izz="0.00020036"/>
    </inertial>
  </link>
  <joint name="sr_joint4" type="revolute">
    <parent link="sr_link3"/>
    <child link="sr_link4"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179939" upper="2.6179939" effort="2.5" velocity="5.76"/>
    <dynamics damping="0.01" friction="0.02"/>
    <freefloat:rotor inertia="1e-7" gear_ratio="193"/>
  </joint>
  <link name="sr_link4">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="5.2e-5" iyz="0" izz="5.8e-5"/>
    </inertial>
  </link>
</robot>
