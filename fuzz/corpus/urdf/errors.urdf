<robot name="bad" xmlns:freefloat="urn:freefloat">
  <link name="a"/>
  <link name="b"><inertial><mass value="-1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="5"/></inertial></link>
  <joint name="j" type="revolte"><parent link="a"/><child link="bb"/><axis xyz="0 0 0"/><freefloat:rotr inertia="x"/></joint>
  <joint name="k" type="planar"><parent link="b"/><child link="a"/></joint>
</robot>
