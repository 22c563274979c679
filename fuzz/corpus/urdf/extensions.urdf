<robot name="ext" xmlns:freefloat="urn:freefloat">
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="slide" type="prismatic">
    <parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.1" effort="100" velocity="1"/>
    <freefloat:compliance stiffness="1e4" damping="2" rest="0.01"/>
    <freefloat:armature value="0.5"/>
  </joint>
  <link name="b"><inertial><mass value="0.5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="spin" type="continuous">
    <parent link="b"/><child link="c"/><axis xyz="0.3 0.4 0.5"/>
  </joint>
  <link name="c"><inertial><mass value="0.5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
</robot>
