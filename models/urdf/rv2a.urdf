<?xml version="1.0"?>
<!-- Mitsubishi RV-2A: teletwin's own description from the maker's published
     dimensions (mm in the comments, m and rad below). Masses, inertias and efforts are
     engineering estimates, not maker data, unless stated. -->
<robot name="rv2a">
  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>
  <material name="accent"><color rgba="0.9 0.5 0.1 1"/></material>
  <!-- joint axes at zero (base frame, mm): J1 +z through 0; J2 +y through (100,0,350); J3 +y through
       (100,0,600); J4 +z through (-30,0,850); J5 +y through (-30,0,850); J6 +z; flange (-30,0,922) -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <mass value="8.0"/>
      <inertia ixx="0.0370667" ixy="0" ixz="0" iyy="0.0370667" iyz="0" izz="0.04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.16"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.16"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0.04 0 0.26" rpy="0 0 0"/>
      <mass value="7.0"/>
      <inertia ixx="0.0345333" ixy="0" ixz="0" iyy="0.0345333" iyz="0" izz="0.0224"/>
    </inertial>
    <visual>
      <origin xyz="0.04 0 0.26" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.2"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.04 0 0.26" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0 -0.02 0.125" rpy="0.3 -0.2 0.5"/>
      <mass value="6.0"/>
      <inertia ixx="0.04" ixy="0.004" ixz="-0.003" iyy="0.035" iyz="0.002" izz="0.012"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.03 0.125" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.33"/></geometry>
      <material name="accent"/>
    </visual>
    <collision>
      <origin xyz="0 -0.03 0.125" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.33"/></geometry>
    </collision>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="-0.06 0.0 0.15" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0325" ixy="0" ixz="0" iyy="0.0325" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="-0.065 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.065 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.00246667" ixy="0" ixz="0" iyy="0.00246667" iyz="0" izz="0.0016"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.00060625" ixy="0" ixz="0" iyy="0.00060625" iyz="0" izz="0.0006125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
    </collision>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="2.80667e-05" ixy="0" ixz="0" iyy="2.80667e-05" iyz="0" izz="4e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.022"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.022"/></geometry>
    </collision>
  </link>
  <link name="flange"/>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.79252680319" upper="2.79252680319" effort="60" velocity="2.61799387799"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.1 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398163397" upper="2.35619449019" effort="60" velocity="2.61799387799"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.872664625997" upper="2.96705972839" effort="30" velocity="3.14159265359"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="-0.13 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.79252680319" upper="2.79252680319" effort="10" velocity="4.18879020479"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="10" velocity="3.14159265359"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="j6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.49065850399" upper="3.49065850399" effort="5" velocity="5.75958653158"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="flange_fixed" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0 0 0.022" rpy="0 0 0"/>
  </joint>
</robot>
