<?xml version="1.0"?>
<!--
  freefloat model: spatial space robot (SR) alone (thesis III.62): a spacecraft-like box base with a
  6-DOF revolute arm. Root link sr_base; load with a free-flyer root: nq = 7 + 6, nv = 6 + 6 = 12
  (III.62 writes the base orientation as Euler angles Rz Ry Rx; the loader uses a quaternion).
  q order after the root: sr_joint1 .. sr_joint6.
  Identical to the SR part of models/spatial_testbed.urdf.
  Units SI. Every value and its source (or EST = our estimate): docs/models.md.
-->
<robot name="space_robot_spatial" xmlns:freefloat="urn:freefloat">

  <!-- ==== Space robot (identical to the SR part of models/spatial_testbed.urdf) ==== -->
  <!-- SR base: spacecraft-like box 0.32 x 0.28 x 0.26 m, 12 kg (EST). Frame b at the centre of its bottom face (the sensor interface). -->
  <link name="sr_base">
    <inertial>
      <origin xyz="0 0 0.13" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.146" ixy="0" ixz="0" iyy="0.17" iyz="0" izz="0.1808"/>
    </inertial>
  </link>
  <joint name="sr_joint1" type="revolute">
    <parent link="sr_base"/>
    <child link="sr_link1"/>
    <origin xyz="0 0 0.26" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="40" velocity="2"/>
    <dynamics damping="0.05" friction="0.2"/>
    <freefloat:rotor inertia="2e-5" gear_ratio="100"/>
  </joint>
  <link name="sr_link1">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0059375" ixy="0" ixz="0" iyy="0.0059375" iyz="0" izz="0.001875"/>
    </inertial>
  </link>
  <joint name="sr_joint2" type="revolute">
    <parent link="sr_link1"/>
    <child link="sr_link2"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="40" velocity="2"/>
    <dynamics damping="0.05" friction="0.2"/>
    <freefloat:rotor inertia="2e-5" gear_ratio="100"/>
  </joint>
  <link name="sr_link2">
    <inertial>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.021217" ixy="0" ixz="0" iyy="0.021217" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <joint name="sr_joint3" type="revolute">
    <parent link="sr_link2"/>
    <child link="sr_link3"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6179939" upper="2.6179939" effort="40" velocity="2"/>
    <dynamics damping="0.05" friction="0.2"/>
    <freefloat:rotor inertia="2e-5" gear_ratio="100"/>
  </joint>
  <link name="sr_link3">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.011709" ixy="0" ixz="0" iyy="0.011709" iyz="0" izz="0.00091875"/>
    </inertial>
  </link>
  <joint name="sr_joint4" type="revolute">
    <parent link="sr_link3"/>
    <child link="sr_link4"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="8" velocity="3"/>
    <dynamics damping="0.01" friction="0.05"/>
    <freefloat:rotor inertia="4e-6" gear_ratio="100"/>
  </joint>
  <link name="sr_link4">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001745" ixy="0" ixz="0" iyy="0.001745" iyz="0" izz="0.00049"/>
    </inertial>
  </link>
  <joint name="sr_joint5" type="revolute">
    <parent link="sr_link4"/>
    <child link="sr_link5"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="8" velocity="3"/>
    <dynamics damping="0.01" friction="0.05"/>
    <freefloat:rotor inertia="4e-6" gear_ratio="100"/>
  </joint>
  <link name="sr_link5">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00126" ixy="0" ixz="0" iyy="0.00126" iyz="0" izz="0.00027"/>
    </inertial>
  </link>
  <joint name="sr_joint6" type="revolute">
    <parent link="sr_link5"/>
    <child link="sr_link6"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="8" velocity="3"/>
    <dynamics damping="0.01" friction="0.05"/>
    <freefloat:rotor inertia="4e-6" gear_ratio="100"/>
  </joint>
  <link name="sr_link6">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00042333" ixy="0" ixz="0" iyy="0.00042333" iyz="0" izz="0.00018"/>
    </inertial>
  </link>
</robot>
