<robot name="fixed_merge">
  <!-- fixed joints with turned frames on both sides of a revolute joint -->
  <link name="base_link"/>
  <link name="adapter">
    <inertial><origin xyz="0.01 0.02 0.03" rpy="0.1 0.2 0.3"/><mass value="2"/><inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial>
    <visual><origin xyz="0.05 0 0"/><geometry><box size="0.02 0.04 0.06"/></geometry><material name="blue"><color rgba="0 0 1 1"/></material></visual>
  </link>
  <link name="l1">
    <inertial><origin xyz="0 0 0.05"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/></inertial>
    <collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.02" length="0.2"/></geometry></collision>
  </link>
  <link name="tool_tip">
    <inertial><origin xyz="0.01 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="mount" type="fixed"><parent link="base_link"/><child link="adapter"/><origin xyz="0.1 0.2 0.3" rpy="0.4 0.5 0.6"/></joint>
  <joint name="j1" type="revolute"><parent link="adapter"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="20" velocity="3"/></joint>
  <joint name="tip" type="fixed"><parent link="l1"/><child link="tool_tip"/><origin xyz="0 0 0.2" rpy="0 0.3 0"/></joint>
</robot>
