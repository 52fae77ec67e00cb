<robot name="bad_inertia_mimic">
  <!-- l1's inertia breaks the triangle inequality (izz > ixx + iyy); finger_r mimics finger_l -->
  <link name="base_link"/>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.01"/></inertial></link>
  <link name="finger_l"><inertial><origin xyz="0 0.02 0"/><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <link name="finger_r"><inertial><origin xyz="0 -0.02 0"/><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="base_link"/><child link="l1"/><axis xyz="0 0 1"/><limit effort="10" velocity="2"/></joint>
  <joint name="finger_l_joint" type="prismatic"><parent link="l1"/><child link="finger_l"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.1"/></joint>
  <joint name="finger_r_joint" type="prismatic"><parent link="l1"/><child link="finger_r"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-0.04" upper="0" effort="20" velocity="0.1"/><mimic joint="finger_l_joint" multiplier="-1" offset="0"/></joint>
</robot>
