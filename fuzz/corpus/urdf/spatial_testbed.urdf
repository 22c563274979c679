<?xml version="1.0"?>
<!--
  freefloat model: spatial free-floating emulation testbed (thesis III.62-III.71).
  KUKA LBR iiwa 14 R820 robotic platform (RP), ATI Mini40 six-axis force-torque sensor as six
  passive compliant joints (III.25-III.27, III.66-III.70, eT_b = Rz Ry Rx), and the spatial space
  robot (SR): a box base with a 6-DOF revolute arm.
  Root link rp_link0 (iiwa base); load with a fixed root. 19 coordinates (III.71), q order:
    rp_joint1 .. rp_joint7, ft_x ft_y ft_z ft_rz ft_ry ft_rx, sr_joint1 .. sr_joint6
  (sensor: dx dy dz dpsi dtheta dphi). Fixed joint rp_flange_joint adds the flange frame, no q.
  The SR part (sr_base and below) is identical to models/space_robot_spatial.urdf.
  Units SI. Every value and its source (or EST = our estimate): docs/models.md.
-->
<robot name="spatial_testbed" xmlns:freefloat="urn:freefloat">

  <!-- ==== Robotic platform: KUKA LBR iiwa 14 R820; kinematics iiwa_stack/Drake, inertias Drake, limits KUKA brochure (via Drake), rotors EST ==== -->
  <link name="rp_link0">
    <inertial>
      <origin xyz="-0.1 0 0.07" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="rp_joint1" type="revolute">
    <parent link="rp_link0"/>
    <child link="rp_link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="320" velocity="1.48353"/>
    <dynamics damping="0.5" friction="0"/>
    <freefloat:rotor inertia="0.00013" gear_ratio="160"/>
  </joint>
  <link name="rp_link1">
    <inertial>
      <origin xyz="0 -0.03 0.12" rpy="0 0 0"/>
      <mass value="5.76"/>
      <inertia ixx="0.033" ixy="0" ixz="0" iyy="0.0333" iyz="0" izz="0.0123"/>
    </inertial>
  </link>
  <joint name="rp_joint2" type="revolute">
    <parent link="rp_link1"/>
    <child link="rp_link2"/>
    <origin xyz="0 0 0.2025" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="320" velocity="1.48353"/>
    <dynamics damping="0.5" friction="0"/>
    <freefloat:rotor inertia="0.00013" gear_ratio="160"/>
  </joint>
  <link name="rp_link2">
    <inertial>
      <origin xyz="0.0003 0.059 0.042" rpy="0 0 0"/>
      <mass value="6.35"/>
      <inertia ixx="0.0305" ixy="0" ixz="0" iyy="0.0304" iyz="0" izz="0.011"/>
    </inertial>
  </link>
  <joint name="rp_joint3" type="revolute">
    <parent link="rp_link2"/>
    <child link="rp_link3"/>
    <origin xyz="0 0.2045 0" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="176" velocity="1.74533"/>
    <dynamics damping="0.5" friction="0"/>
    <freefloat:rotor inertia="8e-5" gear_ratio="160"/>
  </joint>
  <link name="rp_link3">
    <inertial>
      <origin xyz="0 0.03 0.13" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.0238" iyz="0" izz="0.0076"/>
    </inertial>
  </link>
  <joint name="rp_joint4" type="revolute">
    <parent link="rp_link3"/>
    <child link="rp_link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="176" velocity="1.309"/>
    <dynamics damping="0.5" friction="0"/>
    <freefloat:rotor inertia="8e-5" gear_ratio="160"/>
  </joint>
  <link name="rp_link4">
    <inertial>
      <origin xyz="0 0.067 0.034" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.0164" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <joint name="rp_joint5" type="revolute">
    <parent link="rp_link4"/>
    <child link="rp_link5"/>
    <origin xyz="0 0.1845 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="110" velocity="2.26893"/>
    <dynamics damping="0.5" friction="0"/>
    <freefloat:rotor inertia="3e-5" gear_ratio="160"/>
  </joint>
  <link name="rp_link5">
    <inertial>
      <origin xyz="0.0001 0.021 0.076" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.0087" iyz="0" izz="0.00449"/>
    </inertial>
  </link>
  <joint name="rp_joint6" type="revolute">
    <parent link="rp_link5"/>
    <child link="rp_link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951" upper="2.0943951" effort="40" velocity="2.35619"/>
    <dynamics damping="0.5" friction="0"/>
    <freefloat:rotor inertia="1.85e-5" gear_ratio="160"/>
  </joint>
  <link name="rp_link6">
    <inertial>
      <origin xyz="0 0.0006 0.0004" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0049" ixy="0" ixz="0" iyy="0.0047" iyz="0" izz="0.0036"/>
    </inertial>
  </link>
  <joint name="rp_joint7" type="revolute">
    <parent link="rp_link6"/>
    <child link="rp_link7"/>
    <origin xyz="0 0.081 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543262" upper="3.0543262" effort="40" velocity="2.35619"/>
    <dynamics damping="0.5" friction="0"/>
    <freefloat:rotor inertia="1.85e-5" gear_ratio="160"/>
  </joint>
  <link name="rp_link7">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <!-- iiwa flange (media flange face): the RP end-effector frame, 0.045 m from link 7 -->
  <joint name="rp_flange_joint" type="fixed">
    <parent link="rp_link7"/>
    <child link="rp_flange"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
  <link name="rp_flange"/>

  <!-- ==== Force-torque sensor: ATI Mini40 (EST stiffness, mass, size). Joint frames at the sensor tool face, 12.2 mm above the flange (frame e); its 0.050 kg split over the five intermediate bodies ==== -->
  <joint name="ft_x" type="prismatic">
    <parent link="rp_flange"/>
    <child link="ft_link_x"/>
    <origin xyz="0 0 0.0122" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.001" upper="0.001" effort="800" velocity="1"/>
    <freefloat:compliance stiffness="8.2e6" damping="1.24e3" rest="0"/>
  </joint>
  <link name="ft_link_x">
    <inertial>
      <origin xyz="0 0 -0.0061" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.124e-6" ixy="0" ixz="0" iyy="1.124e-6" iyz="0" izz="2e-6"/>
    </inertial>
  </link>
  <joint name="ft_y" type="prismatic">
    <parent link="ft_link_x"/>
    <child link="ft_link_y"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.001" upper="0.001" effort="800" velocity="1"/>
    <freefloat:compliance stiffness="8.2e6" damping="1.24e3" rest="0"/>
  </joint>
  <link name="ft_link_y">
    <inertial>
      <origin xyz="0 0 -0.0061" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.124e-6" ixy="0" ixz="0" iyy="1.124e-6" iyz="0" izz="2e-6"/>
    </inertial>
  </link>
  <joint name="ft_z" type="prismatic">
    <parent link="ft_link_y"/>
    <child link="ft_link_z"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.001" upper="0.001" effort="2400" velocity="1"/>
    <freefloat:compliance stiffness="1.1e7" damping="1.44e3" rest="0"/>
  </joint>
  <link name="ft_link_z">
    <inertial>
      <origin xyz="0 0 -0.0061" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.124e-6" ixy="0" ixz="0" iyy="1.124e-6" iyz="0" izz="2e-6"/>
    </inertial>
  </link>
  <joint name="ft_rz" type="revolute">
    <parent link="ft_link_z"/>
    <child link="ft_link_rz"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="0.05" effort="12" velocity="10"/>
    <freefloat:compliance stiffness="2700" damping="2.24" rest="0"/>
  </joint>
  <link name="ft_link_rz">
    <inertial>
      <origin xyz="0 0 -0.0061" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.124e-6" ixy="0" ixz="0" iyy="1.124e-6" iyz="0" izz="2e-6"/>
    </inertial>
  </link>
  <joint name="ft_ry" type="revolute">
    <parent link="ft_link_rz"/>
    <child link="ft_link_ry"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05" upper="0.05" effort="10" velocity="10"/>
    <freefloat:compliance stiffness="1700" damping="9.97" rest="0"/>
  </joint>
  <link name="ft_link_ry">
    <inertial>
      <origin xyz="0 0 -0.0061" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.124e-6" ixy="0" ixz="0" iyy="1.124e-6" iyz="0" izz="2e-6"/>
    </inertial>
  </link>
  <joint name="ft_rx" type="revolute">
    <parent link="ft_link_ry"/>
    <child link="sr_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.05" upper="0.05" effort="10" velocity="10"/>
    <freefloat:compliance stiffness="1700" damping="9.95" rest="0"/>
  </joint>

  <!-- ==== Space robot (identical to models/space_robot_spatial.urdf) ==== -->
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
