<?xml version="1.0"?>
<!--
  freefloat model: the robotic platform (RP) of the planar testbed alone (thesis III.28):
  Hirata-class Cartesian axes with lead-screw x and y and a rotary axis (Maxon RE 65 drives).
  Root link rp_base (the lab frame); load with a fixed root. 3 coordinates: rp_x rp_y rp_psi.
  The end-effector is the rotary table rp_psi_link, where the sensor and SR are joined
  (models/planar_testbed_composed.yaml). Identical to the RP part of models/planar_testbed.urdf.
  Units SI. Every value and its source (or EST = our estimate): docs/models.md.
-->
<robot name="planar_platform" xmlns:freefloat="urn:freefloat">

  <!-- ==== Robotic platform: Hirata-class Cartesian axes, RE 65 + GP 52 C + 10 mm lead screw ==== -->
  <!-- lab frame (inertial), fixed root; at q = 0 the SR frame b is at its origin -->
  <link name="rp_base"/>
  <!-- lower axis, along world x; moving mass = lower carriage + the whole upper axis -->
  <joint name="rp_x" type="prismatic">
    <parent link="rp_base"/>
    <child link="rp_x_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="0.2" effort="1750" velocity="0.142"/>
    <dynamics damping="100" friction="20"/>
    <freefloat:rotor inertia="0.00014225" gear_ratio="2701.77"/>
  </joint>
  <link name="rp_x_link">
    <inertial>
      <origin xyz="0 0 -0.3" rpy="0 0 0"/>
      <mass value="25"/>
      <inertia ixx="1.0508" ixy="0" ixz="0" iyy="0.076875" iyz="0" izz="1.0677"/>
    </inertial>
  </link>
  <!-- upper axis, along y; moving mass = upper carriage + rotary-axis motor and gearhead -->
  <joint name="rp_y" type="prismatic">
    <parent link="rp_x_link"/>
    <child link="rp_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.16" upper="0.16" effort="1750" velocity="0.142"/>
    <dynamics damping="100" friction="20"/>
    <freefloat:rotor inertia="0.00014225" gear_ratio="2701.77"/>
  </joint>
  <link name="rp_y_link">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.041667" ixy="0" ixz="0" iyy="0.041667" iyz="0" izz="0.066667"/>
    </inertial>
  </link>
  <!-- rotary axis about z (RE 65 + GP 52 C 12:1); +-2 turns, the sensor cable's limit -->
  <joint name="rp_psi" type="revolute">
    <parent link="rp_y_link"/>
    <child link="rp_psi_link"/>
    <origin xyz="0 0 -0.0122" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853" upper="6.2831853" effort="7.97" velocity="32"/>
    <dynamics damping="0.1" friction="0.2"/>
    <freefloat:rotor inertia="0.00013576" gear_ratio="12"/>
  </joint>
  <!-- rotary table: the RP end-effector; the Mini40 sits on it, 12.2 mm high -->
  <link name="rp_psi_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0014625" ixy="0" ixz="0" iyy="0.0014625" iyz="0" izz="0.0027"/>
    </inertial>
  </link>
</robot>
