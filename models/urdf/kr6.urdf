<?xml version="1.0"?>
<!-- KUKA KR 6 R900 sixx: teletwin's own description from the maker's published
     dimensions (mm in the comments, m and rad below). Masses, inertias and efforts are
     engineering estimates, not maker data, unless stated. -->
<robot name="kr6">
  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>
  <material name="accent"><color rgba="0.9 0.5 0.1 1"/></material>
  <!-- axes at zero (base frame, mm): A1 -z through 0; A2 +y through (25,0,400); A3 +y through (480,0,400);
       A4 -x along y=0 z=435; A5 +y through (900,0,435); A6 -x; flange (980,0,435) with z along +x, x along -z. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.0832" ixy="0" ixz="0" iyy="0.0832" iyz="0" izz="0.0864"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.2"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="0.01 0 0.3" rpy="0 0 0"/>
      <mass value="9.0"/>
      <inertia ixx="0.0525" ixy="0" ixz="0" iyy="0.0525" iyz="0" izz="0.045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.2"/></geometry>
      <material name="accent"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="0.225 0 0" rpy="0 0 0"/>
      <mass value="7.0"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.13" iyz="0" izz="0.13"/>
    </inertial>
    <visual>
      <origin xyz="0.2275 0 0" rpy="0 0 0"/>
      <geometry><box size="0.54 0.08 0.1"/></geometry>
      <material name="accent"/>
    </visual>
    <collision>
      <origin xyz="0.2275 0 0" rpy="0 0 0"/>
      <geometry><box size="0.54 0.08 0.1"/></geometry>
    </collision>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="0.06 0 0.03" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.008" ixy="0" ixz="0.001" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
    <visual>
      <origin xyz="0.06 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.18 0.1 0.12"/></geometry>
      <material name="accent"/>
    </visual>
    <collision>
      <origin xyz="0.06 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.18 0.1 0.12"/></geometry>
    </collision>
  </link>
  <link name="link_4">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
      <material name="accent"/>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>
  <link name="link_5">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0008575" ixy="0" ixz="0" iyy="0.0008575" iyz="0" izz="0.000735"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="4e-05" iyz="0" izz="4e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.03"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.03"/></geometry>
    </collision>
  </link>
  <link name="flange"/>
  <joint name="a1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="150" velocity="6.28318530718"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="a2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.025 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.31612557879" upper="0.785398163397" effort="150" velocity="5.23598775598"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="a3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.455 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.72271363311" effort="100" velocity="6.28318530718"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="a4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.12 0 0.035" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.22885911619" upper="3.22885911619" effort="30" velocity="6.6497044501"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="a5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="30" velocity="6.77187749774"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="a6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.10865238198" upper="6.10865238198" effort="15" velocity="10.7337748998"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="flange_fixed" type="fixed">
    <parent link="link_6"/>
    <child link="flange"/>
    <origin xyz="0.03 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
