<?xml version="1.0"?>
<!-- Universal Robots UR5 (CB series): teletwin's URDF of the arm, the same figures as the hand-written MJCF
     models/robots/ur5.xml (the reference; docs/MODELS.md states their sources). Link frames are
     the MJCF body frames at the same joint angles (link i moved by joint i, names as there),
     so per-link masses and inertias are the MJCF's, geoms are the MJCF primitives (a capsule is
     a cylinder and two spheres), and the <teletwin> block carries what URDF cannot state: home
     (the MJCF joint refs), armature, servo kp, acceleration limits, the gripper, pad contacts.
     Joint velocity limits are the maker's rated speeds (the fingers' 0.1 m/s is a placeholder
     teletwin does not read); efforts are the MJCF torque limits. Written by from_mjcf.py.
     Import: teletwin import models/urdf/ur5.urdf --out models/robots/NAME.xml
     The MJCF's own notes follow.

  Universal Robots UR5 (CB series), the arm of seed 003.
  Base frame = the DH base frame the UR controller reports poses in (z up along the base axis).
  UR's standard DH (mm, deg): d = (89.159, 0, 0, 109.15, 94.65, 82.3), a = (0, -425, -392.25, 0, 0, 0),
  alpha = (90, 0, 0, 90, -90, 0), theta offsets 0. Body link_i is DH frame i-1 turned by joint i about
  its z axis: it sits at (a_{i-1}, 0, d_{i-1}) in link_{i-1}, rotated by Rx(alpha_{i-1}); link6 sits on
  the flange, so its frame (and the flange site) is DH frame 6.
  Home: MuJoCo 2.2 requires a keyframe's qpos to cover every joint of the final model, so a key
  with qpos would break every scene that includes this file and adds a free object. The joints'
  ref attributes make qpos0 the home pose (0, -90, 90, -90, -90, 0) deg (tool pointing down), each
  body quat is Rx(alpha_{i-1}) * Rz(home_i), and the home key gives ctrl only.
  Masses: UR's published dynamics parameters for the UR5 (3.7, 8.393, 2.275, 1.219, 1.219, 0.1879 kg)
  with UR's published centres of mass, converted from DH frame i to the body frames here. UR does
  not publish inertia tensors: these are ESTIMATES, solid cylinders of the link envelopes (as in
  ros-industrial's ur_description). The base mass (4 kg) is an estimate (UR5 total 18.4 kg).
  Gripper: a parallel gripper sized like a Robotiq 2F-85 (85 mm stroke, 0.9 kg), an estimate.
  Collision geometry: primitives fitted to the UR5 outline (estimates, +-5 mm).
  Torque limits: UR5 joint sizes 3, 3, 3, 1, 1, 1: 150 N m and 28 N m.
-->
<robot name="ur5">
  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.15 1"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.0072" ixy="0" ixz="0" iyy="0.0072" iyz="0" izz="0.0113"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.025"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="base_plate">
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.025"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.00193 0.063549" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.0103" ixy="0" ixz="0" iyy="0.0103" iyz="0" izz="0.0067"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link1_column">
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.035 0.089159" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.06" length="0.07"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link1_shoulder">
      <origin xyz="0 -0.035 0.089159" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.06" length="0.07"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.0151" ixy="0" ixz="0" iyy="0.1339" iyz="0" izz="0.1339"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_shoulder">
      <origin xyz="0 0 0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.215 0 0.13585" rpy="0 -1.57079632679 0"/>
      <geometry><cylinder radius="0.045" length="0.31"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_arm">
      <origin xyz="-0.215 0 0.13585" rpy="0 -1.57079632679 0"/>
      <geometry><cylinder radius="0.045" length="0.31"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.06 0 0.13585" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_arm_cap0">
      <origin xyz="-0.06 0 0.13585" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.37 0 0.13585" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_arm_cap1">
      <origin xyz="-0.37 0 0.13585" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.425 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.11"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_elbow">
      <origin xyz="-0.425 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.11"/></geometry>
    </collision>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="-0.24225 0 0.0265" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.00284" ixy="0" ixz="0" iyy="0.03056" iyz="0" izz="0.03056"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.11"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_elbow">
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.11"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2 0 0.01615" rpy="0 -1.57079632679 0"/>
      <geometry><cylinder radius="0.038" length="0.3"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_arm">
      <origin xyz="-0.2 0 0.01615" rpy="0 -1.57079632679 0"/>
      <geometry><cylinder radius="0.038" length="0.3"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.05 0 0.01615" rpy="0 0 0"/>
      <geometry><sphere radius="0.038"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_arm_cap0">
      <origin xyz="-0.05 0 0.01615" rpy="0 0 0"/>
      <geometry><sphere radius="0.038"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.35 0 0.01615" rpy="0 0 0"/>
      <geometry><sphere radius="0.038"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_arm_cap1">
      <origin xyz="-0.35 0 0.01615" rpy="0 0 0"/>
      <geometry><sphere radius="0.038"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.39225 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.07"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_wrist1">
      <origin xyz="-0.39225 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.07"/></geometry>
    </collision>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0 -0.01634 0.10735" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00208" ixy="0" ixz="0" iyy="0.00208" iyz="0" izz="0.00123"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link4_wrist1">
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.0025 0.10915" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.045" length="0.085"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link4_wrist2">
      <origin xyz="0 0.0025 0.10915" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.045" length="0.085"/></geometry>
    </collision>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0 0.01634 0.09285" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00208" ixy="0" ixz="0" iyy="0.00208" iyz="0" izz="0.00123"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.067325" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.05465"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link5_wrist2">
      <origin xyz="0 0 0.067325" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.05465"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.015 0.09465" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link5_wrist3">
      <origin xyz="0 0.015 0.09465" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
    </collision>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.031289" rpy="0 0 0"/>
      <mass value="0.8879"/>
      <inertia ixx="0.00117" ixy="0" ixz="0" iyy="0.00098" iyz="0" izz="0.00089"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0315" length="0.012"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link6_flange">
      <origin xyz="0 0 -0.006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0315" length="0.012"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.09 0.08"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="gripper_palm">
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.09 0.08"/></geometry>
    </collision>
  </link>
  <link name="tool0"/>
  <link name="tcp"/>
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.009 0.03" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.4e-05" ixy="0" ixz="0" iyy="3.5e-05" iyz="0" izz="5e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0.011 0.03" rpy="0 0 0"/>
      <geometry><box size="0.022 0.01 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="finger_left_bar">
      <origin xyz="0 0.011 0.03" rpy="0 0 0"/>
      <geometry><box size="0.022 0.01 0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.003 0.042" rpy="0 0 0"/>
      <geometry><box size="0.022 0.006 0.036"/></geometry>
      <material name="dark"/>
    </visual>
    <collision name="finger_left_pad">
      <origin xyz="0 0.003 0.042" rpy="0 0 0"/>
      <geometry><box size="0.022 0.006 0.036"/></geometry>
    </collision>
  </link>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.009 0.03" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.4e-05" ixy="0" ixz="0" iyy="3.5e-05" iyz="0" izz="5e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.011 0.03" rpy="0 0 0"/>
      <geometry><box size="0.022 0.01 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="finger_right_bar">
      <origin xyz="0 -0.011 0.03" rpy="0 0 0"/>
      <geometry><box size="0.022 0.01 0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.003 0.042" rpy="0 0 0"/>
      <geometry><box size="0.022 0.006 0.036"/></geometry>
      <material name="dark"/>
    </visual>
    <collision name="finger_right_pad">
      <origin xyz="0 -0.003 0.042" rpy="0 0 0"/>
      <geometry><box size="0.022 0.006 0.036"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="150" velocity="3.14159265359"/>
    <dynamics damping="19" friction="0"/>
  </joint>
  <joint name="shoulder_lift" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.089159" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="150" velocity="3.14159265359"/>
    <dynamics damping="19" friction="0"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="150" velocity="3.14159265359"/>
    <dynamics damping="19" friction="0"/>
  </joint>
  <joint name="wrist_1" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="28" velocity="3.14159265359"/>
    <dynamics damping="3.6" friction="0"/>
  </joint>
  <joint name="wrist_2" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.10915" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="28" velocity="3.14159265359"/>
    <dynamics damping="3.6" friction="0"/>
  </joint>
  <joint name="wrist_3" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0.0823 0.09465" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530718" upper="6.28318530718" effort="28" velocity="3.14159265359"/>
    <dynamics damping="3.6" friction="0"/>
  </joint>
  <joint name="tool0_fixed" type="fixed">
    <parent link="link6"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="tcp_fixed" type="fixed">
    <parent link="link6"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.122" rpy="0 0 0"/>
  </joint>
  <joint name="finger_left" type="prismatic">
    <parent link="link6"/>
    <child link="finger_left"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.0425" effort="100" velocity="0.1"/>
    <dynamics damping="30" friction="0"/>
  </joint>
  <joint name="finger_right" type="prismatic">
    <parent link="link6"/>
    <child link="finger_right"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.0425" effort="100" velocity="0.1"/>
    <dynamics damping="30" friction="0"/>
    <mimic joint="finger_left" multiplier="1" offset="0"/>
  </joint>
  <teletwin>
    <joint name="shoulder_pan" armature="0.5" kp="200000" max_accel="15.7079632679"/>
    <joint name="shoulder_lift" home="-1.57079632679" armature="0.5" kp="200000" max_accel="15.7079632679"/>
    <joint name="elbow" home="1.57079632679" armature="0.5" kp="200000" max_accel="15.7079632679"/>
    <joint name="wrist_1" home="-1.57079632679" armature="0.1" kp="10000" max_accel="15.7079632679"/>
    <joint name="wrist_2" home="-1.57079632679" armature="0.1" kp="10000" max_accel="15.7079632679"/>
    <joint name="wrist_3" armature="0.1" kp="10000" max_accel="15.7079632679"/>
    <joint name="finger_left" armature="0.01"/>
    <joint name="finger_right" armature="0.01"/>
    <gripper joint="finger_left" kp="2000"/>
    <tcp link="tcp"/>
    <collision name="base_plate" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link1_column" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link1_shoulder" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_shoulder" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_arm" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_arm_cap0" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_arm_cap1" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_elbow" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_elbow" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_arm" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_arm_cap0" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_arm_cap1" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_wrist1" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link4_wrist1" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link4_wrist2" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link5_wrist2" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link5_wrist3" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link6_flange" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="gripper_palm" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="finger_left_bar" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="finger_left_pad" condim="4" friction="1.5 0.02 0.001" solimp="0.99 0.9999 0.0005" solref="0.002 1"/>
    <collision name="finger_right_bar" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="finger_right_pad" condim="4" friction="1.5 0.02 0.001" solimp="0.99 0.9999 0.0005" solref="0.002 1"/>
  </teletwin>
</robot>
