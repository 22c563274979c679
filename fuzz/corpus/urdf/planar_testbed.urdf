<?xml version="1.0"?>
<!--
  freefloat model: planar free-floating emulation testbed (thesis III.28). Hirata-class Cartesian
  robotic platform (RP) with lead-screw x and y axes and a rotary axis (Maxon RE 65 drives), an
  ATI Mini40 used as a 3-axis sensor (passive compliant joints dx dy dpsi, III.25-III.27), and the
  planar space robot (SR): base, momentum wheel and a 4-link arm with links along x at q = 0.
  All in-plane motion is x, y (prismatic) and rotation about z; gravity is -z (horizontal plane).
  Root link rp_base (the lab frame); load with a fixed root. 11 coordinates, q order (III.28):
    rp_x rp_y rp_psi, ft_x ft_y ft_rz, sr_wheel, sr_joint1 .. sr_joint4
  The SR part (sr_base and below) is identical to models/space_robot_planar.urdf.
  Units SI. Every value and its source (or EST = our estimate): docs/models.md.
-->
<robot name="planar_testbed" xmlns:freefloat="urn:freefloat">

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

  <!-- ==== Force-torque sensor: ATI Mini40 as 3 in-plane compliant axes (EST stiffness); its 0.050 kg split over the two intermediate bodies ==== -->
  <joint name="ft_x" type="prismatic">
    <parent link="rp_psi_link"/>
    <child link="ft_link_x"/>
    <origin xyz="0 0 0.0122" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.001" upper="0.001" effort="800" velocity="1"/>
    <freefloat:compliance stiffness="8.2e6" damping="525" rest="0"/>
  </joint>
  <link name="ft_link_x">
    <inertial>
      <origin xyz="0 0 -0.0061" rpy="0 0 0"/>
      <mass value="0.025"/>
      <inertia ixx="2.8101e-6" ixy="0" ixz="0" iyy="2.8101e-6" iyz="0" izz="5e-6"/>
    </inertial>
  </link>
  <joint name="ft_y" type="prismatic">
    <parent link="ft_link_x"/>
    <child link="ft_link_y"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.001" upper="0.001" effort="800" velocity="1"/>
    <freefloat:compliance stiffness="8.2e6" damping="525" rest="0"/>
  </joint>
  <link name="ft_link_y">
    <inertial>
      <origin xyz="0 0 -0.0061" rpy="0 0 0"/>
      <mass value="0.025"/>
      <inertia ixx="2.8101e-6" ixy="0" ixz="0" iyy="2.8101e-6" iyz="0" izz="5e-6"/>
    </inertial>
  </link>
  <joint name="ft_rz" type="revolute">
    <parent link="ft_link_y"/>
    <child link="sr_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="0.05" effort="12" velocity="10"/>
    <freefloat:compliance stiffness="2700" damping="1.73" rest="0"/>
  </joint>

  <!-- ==== Space robot (identical to models/space_robot_planar.urdf) ==== -->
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
