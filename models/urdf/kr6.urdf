<?xml version="1.0"?>
<!-- KUKA KR 6 R900 sixx: teletwin's URDF of the arm, the same figures as the hand-written MJCF
     models/robots/kr6.xml (the reference; docs/MODELS.md states their sources). Link frames are
     the MJCF body frames at the same joint angles (link i moved by joint i, names as there),
     so per-link masses and inertias are the MJCF's, geoms are the MJCF primitives (a capsule is
     a cylinder and two spheres), and the <teletwin> block carries what URDF cannot state: home
     (the MJCF joint refs), armature, servo kp, acceleration limits, the gripper, pad contacts.
     Joint velocity limits are the maker's rated speeds (the fingers' 0.1 m/s is a placeholder
     teletwin does not read); efforts are the MJCF torque limits. Written by from_mjcf.py.
     Import: teletwin import models/urdf/kr6.urdf --out models/robots/NAME.xml
     The MJCF's own notes follow.

  KUKA KR 6 R900 sixx (KR AGILUS), the arm of seed 002 ("Kuka KR6").
  Frames: KUKA's base frame (robot ROBROOT): z up, x forward; at all axes zero the arm lies
  horizontal along +x. Body frames link1..link5 are parallel to the base frame at zero; the numbers
  below are the zero-configuration geometry (docs/MODELS.md):
    A1 -z through (0, 0, 0)        A2 +y through (25, 0, 400)    A3 +y through (480, 0, 400)
    A4 -x along y = 0, z = 435     A5 +y through (900, 0, 435)   A6 -x along y = 0, z = 435
    flange centre (980, 0, 435) mm
  Flange frame (site flange, body link6): z out of the flange (+x_base at zero), x = -z_base,
  y = +y_base, i.e. the base frame turned +90 deg about y. A6 turns about -z_flange.
  Home: MuJoCo 2.2 requires a keyframe's qpos to cover every joint of the final model, so a key
  with qpos would break every scene that includes this file and adds a free object. The joints'
  ref attributes make qpos0 the home pose (0, -90, 90, 0, 90, 0) deg (KUKA's HOME with A5 = 90,
  gripper pointing down), the bodies carry the matching rotation, and the home key gives ctrl only.
  Masses and inertias are ESTIMATES: 52 kg total (KUKA data sheet mass of the KR 6 R900 sixx,
  about 52 kg) shared over the links by volume, inertias of solid boxes or cylinders of the link
  envelopes. Torque limits are estimates (gravity of the stretched arm with 6 kg payload x 2.4).
  Collision geometry: primitives fitted to the KR AGILUS outline (estimates, +-10 mm).
-->
<robot name="kr6">
  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.15 1"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="15"/>
      <inertia ixx="0.095" ixy="0" ixz="0" iyy="0.095" iyz="0" izz="0.091"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.02"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="base_foot">
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.02"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.2"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="base_column">
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0.01 0 0.3" rpy="0 0 0"/>
      <mass value="14"/>
      <inertia ixx="0.14" ixy="0" ixz="0" iyy="0.14" iyz="0" izz="0.07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.265" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.13"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link1_carousel">
      <origin xyz="0 0 0.265" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.13"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.025 -0.005 0.4" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.08" length="0.19"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link1_shoulder">
      <origin xyz="0.025 -0.005 0.4" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.08" length="0.19"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.0144" ixy="0" ixz="0" iyy="0.145" iyz="0" izz="0.145"/>
    </inertial>
    <visual>
      <origin xyz="0.23 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.06" length="0.3"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_arm">
      <origin xyz="0.23 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.06" length="0.3"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_arm_cap0">
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.38 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_arm_cap1">
      <origin xyz="0.38 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0.03 0 0.025" rpy="0 0 0"/>
      <mass value="7"/>
      <inertia ixx="0.0229" ixy="0" ixz="0" iyy="0.0264" iyz="0" izz="0.0264"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_hub">
      <origin xyz="0 0 0" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.03 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.14 0.12 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_housing">
      <origin xyz="0.03 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.14 0.12 0.12"/></geometry>
    </collision>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.0325" iyz="0" izz="0.0325"/>
    </inertial>
    <visual>
      <origin xyz="0.13 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link4_arm">
      <origin xyz="0.13 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link4_arm_cap0">
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.24 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link4_arm_cap1">
      <origin xyz="0.24 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.1 0.08"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link4_fork">
      <origin xyz="0.3 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.1 0.08"/></geometry>
    </collision>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0016" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link5_hub">
      <origin xyz="0 0 0" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.03 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.035" length="0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link5_wrist">
      <origin xyz="0.03 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.035" length="0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link5_wrist_cap0">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link5_wrist_cap1">
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
    </collision>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.03267" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00249" ixy="0" ixz="0" iyy="0.00139" iyz="0" izz="0.00217"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.004" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.008"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link6_flange">
      <origin xyz="0 0 -0.004" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.008"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.08 0.14 0.08"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="gripper_palm">
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.08 0.14 0.08"/></geometry>
    </collision>
  </link>
  <link name="flange"/>
  <link name="tcp"/>
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.01 0.045" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7e-05" ixy="0" ixz="0" iyy="7.5e-05" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0.012 0.045" rpy="0 0 0"/>
      <geometry><box size="0.03 0.012 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="finger_left_bar">
      <origin xyz="0 0.012 0.045" rpy="0 0 0"/>
      <geometry><box size="0.03 0.012 0.09"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.003 0.065" rpy="0 0 0"/>
      <geometry><box size="0.03 0.006 0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <collision name="finger_left_pad">
      <origin xyz="0 0.003 0.065" rpy="0 0 0"/>
      <geometry><box size="0.03 0.006 0.05"/></geometry>
    </collision>
  </link>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.01 0.045" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7e-05" ixy="0" ixz="0" iyy="7.5e-05" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.012 0.045" rpy="0 0 0"/>
      <geometry><box size="0.03 0.012 0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="finger_right_bar">
      <origin xyz="0 -0.012 0.045" rpy="0 0 0"/>
      <geometry><box size="0.03 0.012 0.09"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.003 0.065" rpy="0 0 0"/>
      <geometry><box size="0.03 0.006 0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <collision name="finger_right_pad">
      <origin xyz="0 -0.003 0.065" rpy="0 0 0"/>
      <geometry><box size="0.03 0.006 0.05"/></geometry>
    </collision>
  </link>
  <joint name="A1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="200" velocity="6.28318530718"/>
    <dynamics damping="12.7" friction="0"/>
  </joint>
  <joint name="A2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.025 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.31612557879" upper="0.785398163397" effort="300" velocity="5.23598775598"/>
    <dynamics damping="22.9" friction="0"/>
  </joint>
  <joint name="A3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.455 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.72271363311" effort="150" velocity="6.28318530718"/>
    <dynamics damping="9.5" friction="0"/>
  </joint>
  <joint name="A4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.1 0 0.035" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.22885911619" upper="3.22885911619" effort="40" velocity="6.6497044501"/>
    <dynamics damping="2.4" friction="0"/>
  </joint>
  <joint name="A5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.32 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="40" velocity="6.77187749774"/>
    <dynamics damping="2.4" friction="0"/>
  </joint>
  <joint name="A6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.08 0 0" rpy="0 1.57079632679 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-6.10865238198" upper="6.10865238198" effort="20" velocity="10.7337748998"/>
    <dynamics damping="0.75" friction="0"/>
  </joint>
  <joint name="flange_fixed" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="tcp_fixed" type="fixed">
    <parent link="link6"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.145" rpy="0 0 0"/>
  </joint>
  <joint name="finger_left" type="prismatic">
    <parent link="link6"/>
    <child link="finger_left"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.05" effort="40" velocity="0.1"/>
    <dynamics damping="30" friction="0"/>
  </joint>
  <joint name="finger_right" type="prismatic">
    <parent link="link6"/>
    <child link="finger_right"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.05" effort="40" velocity="0.1"/>
    <dynamics damping="30" friction="0"/>
    <mimic joint="finger_left" multiplier="1" offset="0"/>
  </joint>
  <teletwin>
    <joint name="A1" armature="0.5" kp="200000" max_accel="31.4159265359"/>
    <joint name="A2" home="-1.57079632679" armature="0.5" kp="200000" max_accel="26.1799387799"/>
    <joint name="A3" home="1.57079632679" armature="0.5" kp="200000" max_accel="31.4159265359"/>
    <joint name="A4" armature="0.1" kp="20000" max_accel="33.2485222505"/>
    <joint name="A5" home="1.57079632679" armature="0.1" kp="20000" max_accel="33.8593874887"/>
    <joint name="A6" armature="0.1" kp="5000" max_accel="53.6688744988"/>
    <joint name="finger_left" armature="0.01"/>
    <joint name="finger_right" armature="0.01"/>
    <gripper joint="finger_left" kp="2000"/>
    <tcp link="tcp"/>
    <collision name="base_foot" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="base_column" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link1_carousel" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link1_shoulder" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_arm" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_arm_cap0" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_arm_cap1" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_hub" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_housing" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link4_arm" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link4_arm_cap0" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link4_arm_cap1" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link4_fork" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link5_hub" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link5_wrist" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link5_wrist_cap0" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link5_wrist_cap1" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link6_flange" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="gripper_palm" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="finger_left_bar" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="finger_left_pad" condim="4" friction="1.5 0.02 0.001" solimp="0.99 0.9999 0.0005" solref="0.002 1"/>
    <collision name="finger_right_bar" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="finger_right_pad" condim="4" friction="1.5 0.02 0.001" solimp="0.99 0.9999 0.0005" solref="0.002 1"/>
  </teletwin>
</robot>
