<?xml version="1.0"?>
<!-- Mitsubishi RV-2A: teletwin's URDF of the arm, the same figures as the hand-written MJCF
     models/robots/rv2a.xml (the reference; docs/MODELS.md states their sources). Link frames are
     the MJCF body frames at the same joint angles (link i moved by joint i, names as there),
     so per-link masses and inertias are the MJCF's, geoms are the MJCF primitives (a capsule is
     a cylinder and two spheres), and the <teletwin> block carries what URDF cannot state: home
     (the MJCF joint refs), armature, servo kp, acceleration limits, the gripper, pad contacts.
     Joint velocity limits are the maker's rated speeds (the fingers' 0.1 m/s is a placeholder
     teletwin does not read); efforts are the MJCF torque limits. Written by from_mjcf.py.
     Import: teletwin import models/urdf/rv2a.urdf --out models/robots/NAME.xml
     The MJCF's own notes follow.

  Mitsubishi RV-2A, six-axis vertical articulated arm (seed 000 Fig. 3.9, Table 3.4; seed 001).
  Frames: base frame at the mounting surface, z up, x forward. Body frames are parallel to the base
  frame at all joints zero; the numbers below are the zero-configuration geometry (docs/MODELS.md).
    J1 +z through (0, 0, 0)        J2 +y through (100, 0, 350)   J3 +y through (100, 0, 600)
    J4 +z through (-30, 0, 850)    J5 +y through (-30, 0, 850)   J6 +z,  flange (-30, 0, 922) mm
  The 72 mm from the wrist centre to the flange is an ESTIMATE taken from the RV-2AJ (the RV-2A's
  figure is not in the seeds); everything else reproduces 000 Table 3.4's 621 mm reach.
  Sign convention: seed 000 Table 3.4 (J2 -45..+135 deg, positive J2 tilts the upper arm forward).
  Seed 001 Table 1 prints J2 -135..+45 deg: the same joint with the opposite sign; a J2 angle of
  001 is -J2 here.
  Home: MuJoCo 2.2 requires a keyframe's qpos to cover every joint of the final model, so a key
  with qpos would break every scene that includes this file and adds a free object. The joints'
  ref attributes therefore make qpos0 the home pose (J3 = 90, J5 = 90 deg: gripper pointing down),
  the bodies carry the matching rotation, and the home key gives ctrl only (its qpos is qpos0).
  Masses and inertias are ESTIMATES: 37 kg total (Mitsubishi's catalogue mass of the RV-2A)
  shared over the links by volume, each inertia that of a solid box or cylinder of the link's
  envelope. Collision geometry: primitives fitted to the outline of the arm (estimates, +-10 mm).
-->
<robot name="rv2a">
  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.15 1"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.09" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.22 0.22 0.02"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="base_foot">
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.22 0.22 0.02"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.2"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="base_column">
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0.03 0 0.3" rpy="0 0 0"/>
      <mass value="9"/>
      <inertia ixx="0.051" ixy="0" ixz="0" iyy="0.051" iyz="0" izz="0.029"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link1_turret">
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.09"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.05 0 0.35" rpy="0 0 0"/>
      <geometry><box size="0.16 0.12 0.14"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link1_shoulder">
      <origin xyz="0.05 0 0.35" rpy="0 0 0"/>
      <geometry><box size="0.16 0.12 0.14"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1 0 0.35" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.065" length="0.15"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link1_j2_hub">
      <origin xyz="0.1 0 0.35" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.065" length="0.15"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.049" ixy="0" ixz="0" iyy="0.049" iyz="0" izz="0.0075"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.19"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_arm">
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.19"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_arm_cap0">
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_arm_cap1">
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.25" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link2_elbow_hub">
      <origin xyz="0 0 0.25" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="-0.09 0 0.06" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.023" ixy="0" ixz="0" iyy="0.033" iyz="0" izz="0.023"/>
    </inertial>
    <visual>
      <origin xyz="-0.065 0 0" rpy="0 -1.57079632679 0"/>
      <geometry><cylinder radius="0.045" length="0.13"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_elbow">
      <origin xyz="-0.065 0 0" rpy="0 -1.57079632679 0"/>
      <geometry><cylinder radius="0.045" length="0.13"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_elbow_cap0">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.13 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_elbow_cap1">
      <origin xyz="-0.13 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.13 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.14"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_forearm">
      <origin xyz="-0.13 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.14"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.13 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_forearm_cap0">
      <origin xyz="-0.13 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.13 0 0.14" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link3_forearm_cap1">
      <origin xyz="-0.13 0 0.14" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0054" ixy="0" ixz="0" iyy="0.0054" iyz="0" izz="0.0025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0725" rpy="0 0 0"/>
      <geometry><cylinder radius="0.042" length="0.075"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link4_forearm">
      <origin xyz="0 0 -0.0725" rpy="0 0 0"/>
      <geometry><cylinder radius="0.042" length="0.075"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.05 0.09 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link4_fork">
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.05 0.09 0.06"/></geometry>
    </collision>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00076" ixy="0" ixz="0" iyy="0.00076" iyz="0" izz="0.00045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.032" length="0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link5_hub">
      <origin xyz="0 0 0" rpy="-1.57079632679 0 0"/>
      <geometry><cylinder radius="0.032" length="0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.055"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link5_wrist">
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.055"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link5_wrist_cap0">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link5_wrist_cap1">
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00019" ixy="0" ixz="0" iyy="9.3e-05" iyz="0" izz="0.00019"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.01"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="link6_flange">
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.01"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.04 0.07 0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="gripper_palm">
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.04 0.07 0.04"/></geometry>
    </collision>
  </link>
  <link name="flange"/>
  <link name="tcp"/>
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.008 0.03" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="9.4e-06" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1.4e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="finger_left_bar">
      <origin xyz="0 0.01 0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.003 0.048" rpy="0 0 0"/>
      <geometry><box size="0.02 0.006 0.024"/></geometry>
      <material name="dark"/>
    </visual>
    <collision name="finger_left_pad">
      <origin xyz="0 0.003 0.048" rpy="0 0 0"/>
      <geometry><box size="0.02 0.006 0.024"/></geometry>
    </collision>
  </link>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.008 0.03" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="9.4e-06" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1.4e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.01 0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="finger_right_bar">
      <origin xyz="0 -0.01 0.03" rpy="0 0 0"/>
      <geometry><box size="0.02 0.008 0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.003 0.048" rpy="0 0 0"/>
      <geometry><box size="0.02 0.006 0.024"/></geometry>
      <material name="dark"/>
    </visual>
    <collision name="finger_right_pad">
      <origin xyz="0 -0.003 0.048" rpy="0 0 0"/>
      <geometry><box size="0.02 0.006 0.024"/></geometry>
    </collision>
  </link>
  <joint name="J1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.79252680319" upper="2.79252680319" effort="80" velocity="2.61799387799"/>
    <dynamics damping="12.2" friction="0"/>
  </joint>
  <joint name="J2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.1 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398163397" upper="2.35619449019" effort="120" velocity="2.61799387799"/>
    <dynamics damping="18.3" friction="0"/>
  </joint>
  <joint name="J3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.872664625997" upper="2.96705972839" effort="80" velocity="3.14159265359"/>
    <dynamics damping="10.2" friction="0"/>
  </joint>
  <joint name="J4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="-0.13 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.79252680319" upper="2.79252680319" effort="20" velocity="4.18879020479"/>
    <dynamics damping="1.9" friction="0"/>
  </joint>
  <joint name="J5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="20" velocity="3.14159265359"/>
    <dynamics damping="2.5" friction="0"/>
  </joint>
  <joint name="J6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.072" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.49065850399" upper="3.49065850399" effort="10" velocity="5.75958653158"/>
    <dynamics damping="0.7" friction="0"/>
  </joint>
  <joint name="flange_fixed" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="tcp_fixed" type="fixed">
    <parent link="link6"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.088" rpy="0 0 0"/>
  </joint>
  <joint name="finger_left" type="prismatic">
    <parent link="link6"/>
    <child link="finger_left"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.02" effort="8" velocity="0.1"/>
    <dynamics damping="20" friction="0"/>
  </joint>
  <joint name="finger_right" type="prismatic">
    <parent link="link6"/>
    <child link="finger_right"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.02" effort="8" velocity="0.1"/>
    <dynamics damping="20" friction="0"/>
    <mimic joint="finger_left" multiplier="1" offset="0"/>
  </joint>
  <teletwin>
    <joint name="J1" armature="0.2" kp="100000" max_accel="13.08996939"/>
    <joint name="J2" armature="0.2" kp="100000" max_accel="13.08996939"/>
    <joint name="J3" home="1.57079632679" armature="0.2" kp="100000" max_accel="15.7079632679"/>
    <joint name="J4" armature="0.03" kp="10000" max_accel="20.9439510239"/>
    <joint name="J5" home="1.57079632679" armature="0.03" kp="10000" max_accel="15.7079632679"/>
    <joint name="J6" armature="0.03" kp="2000" max_accel="28.7979326579"/>
    <joint name="finger_left" armature="0.005"/>
    <joint name="finger_right" armature="0.005"/>
    <gripper joint="finger_left" kp="3000"/>
    <tcp link="tcp"/>
    <collision name="base_foot" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="base_column" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link1_turret" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link1_shoulder" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link1_j2_hub" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_arm" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_arm_cap0" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_arm_cap1" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link2_elbow_hub" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_elbow" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_elbow_cap0" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_elbow_cap1" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_forearm" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_forearm_cap0" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link3_forearm_cap1" condim="3" friction="0.8 0.005 0.0001"/>
    <collision name="link4_forearm" condim="3" friction="0.8 0.005 0.0001"/>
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
