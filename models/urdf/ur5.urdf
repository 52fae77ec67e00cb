<?xml version="1.0"?>
<!-- Universal Robots UR5 (CB): teletwin's own description from the maker's published
     dimensions (mm in the comments, m and rad below). Masses, inertias and efforts are
     engineering estimates, not maker data, unless stated. -->
<robot name="ur5">
  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>
  <material name="accent"><color rgba="0.9 0.5 0.1 1"/></material>
  <!-- standard DH (mm, deg): d = 89.159 0 0 109.15 94.65 82.3; a = 0 -425 -392.25 0 0 0;
       alpha = 90 0 0 90 -90 0. Link i frame = DH frame i-1 turned by q_i; joint i+1 origin = Tz(d_i) Tx(a_i) Rx(alpha_i).
       Masses are the maker's (kg): 3.7 8.393 2.275 1.219 1.219 0.1879; tool0 = DH frame 6. -->
  <link name="base_link"/>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.0102675" ixy="0" ixz="0" iyy="0.0102675" iyz="0" izz="0.00666"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.136" rpy="0 1.5707963267948966 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.132679" ixy="0" ixz="0" iyy="0.132679" iyz="0" izz="0.0127"/>
    </inertial>
    <visual>
      <origin xyz="-0.2125 0 0.136" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.425"/></geometry>
      <material name="accent"/>
    </visual>
    <collision>
      <origin xyz="-0.2125 0 0.136" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.425"/></geometry>
    </collision>
  </link>
  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.196 0 0.016" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.0049" ixy="0" ixz="0" iyy="0.0312" iyz="0" izz="0.0312"/>
    </inertial>
    <visual>
      <origin xyz="-0.196 0 0.016" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.39"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.196 0 0.016" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.39"/></geometry>
    </collision>
  </link>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00150343" ixy="0" ixz="0" iyy="0.00150343" iyz="0" izz="0.0009752"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00150343" ixy="0" ixz="0" iyy="0.00150343" iyz="0" izz="0.0009752"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="0.1879"/>
      <inertia ixx="7.31557e-05" ixy="0" ixz="0" iyy="7.31557e-05" iyz="0" izz="9.62048e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="tool0"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="150" velocity="3.14159265359"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="150" velocity="3.14159265359"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="150" velocity="3.14159265359"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="28" velocity="3.14159265359"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="28" velocity="3.14159265359"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="28" velocity="3.14159265359"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="tool0_fixed" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>
</robot>
