<!--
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
<mujoco model="ur5">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.001"/>

  <default>
    <default class="ur5">
      <geom type="cylinder" rgba="0.70 0.72 0.75 1" condim="3" friction="0.8 0.005 0.0001"/>
      <joint type="hinge" axis="0 0 1" limited="true" range="-360 360"/>
      <default class="ur5_size3">
        <joint damping="12" armature="0.5"/>
      </default>
      <default class="ur5_size1">
        <joint damping="2.2" armature="0.1"/>
      </default>
      <default class="ur5_pad">
        <geom type="box" rgba="0.15 0.15 0.15 1" condim="4" friction="1.5 0.02 0.001"
              solimp="0.95 0.99 0.001" solref="0.004 1"/>
      </default>
      <default class="ur5_finger">
        <geom type="box" rgba="0.25 0.25 0.28 1"/>
        <joint type="slide" range="0 0.0425" damping="30" armature="0.01"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base" childclass="ur5">
      <!-- 4 kg estimate -->
      <inertial pos="0 0 0.025" mass="4" diaginertia="0.0072 0.0072 0.0113"/>
      <geom name="base_plate" fromto="0 0 0 0 0 0.045" size="0.075"/>

      <body name="link1">
        <!-- 3.7 kg at UR's c1 = (0, -25.61, 1.93) mm in DH frame 1 -->
        <inertial pos="0 -0.00193 0.063549" mass="3.7" diaginertia="0.0103 0.0103 0.0067"/>
        <joint name="shoulder_pan" class="ur5_size3"/>
        <geom name="link1_column" fromto="0 0 0.045 0 0 0.135" size="0.06"/>
        <geom name="link1_shoulder" fromto="0 0 0.089159 0 -0.07 0.089159" size="0.06"/>

        <body name="link2" pos="0 0 0.089159" quat="0.5 0.5 0.5 -0.5">
          <!-- 8.393 kg at c2 = (212.5, 0, 113.36) mm in DH frame 2 -->
          <inertial pos="-0.2125 0 0.11336" mass="8.393" diaginertia="0.0151 0.1339 0.1339"/>
          <joint name="shoulder_lift" class="ur5_size3" ref="-90"/>
          <geom name="link2_shoulder" fromto="0 0 0.07 0 0 0.19" size="0.06"/>
          <geom name="link2_arm" type="capsule" fromto="-0.06 0 0.13585 -0.37 0 0.13585" size="0.045"/>
          <geom name="link2_elbow" fromto="-0.425 0 0.08 -0.425 0 0.19" size="0.055"/>

          <body name="link3" pos="-0.425 0 0" quat="0.707106781 0 0 0.707106781">
            <!-- 2.275 kg at c3 = (150, 0, 26.5) mm in DH frame 3 -->
            <inertial pos="-0.24225 0 0.0265" mass="2.275" diaginertia="0.00284 0.03056 0.03056"/>
            <joint name="elbow" class="ur5_size3" ref="90"/>
            <geom name="link3_elbow" fromto="0 0 -0.03 0 0 0.08" size="0.05"/>
            <geom name="link3_arm" type="capsule" fromto="-0.05 0 0.01615 -0.35 0 0.01615" size="0.038"/>
            <geom name="link3_wrist1" fromto="-0.39225 0 -0.02 -0.39225 0 0.05" size="0.045"/>

            <body name="link4" pos="-0.39225 0 0" quat="0.707106781 0 0 -0.707106781">
              <!-- 1.219 kg at c4 = (0, -1.8, 16.34) mm in DH frame 4 -->
              <inertial pos="0 -0.01634 0.10735" mass="1.219" diaginertia="0.00208 0.00208 0.00123"/>
              <joint name="wrist_1" class="ur5_size1" ref="-90"/>
              <geom name="link4_wrist1" fromto="0 0 0.05 0 0 0.15" size="0.045"/>
              <geom name="link4_wrist2" fromto="0 0.045 0.10915 0 -0.04 0.10915" size="0.045"/>

              <body name="link5" pos="0 0 0.10915" quat="0.5 0.5 0.5 -0.5">
                <!-- 1.219 kg at c5 = (0, 1.8, 16.34) mm in DH frame 5 -->
                <inertial pos="0 0.01634 0.09285" mass="1.219" diaginertia="0.00208 0.00208 0.00123"/>
                <joint name="wrist_2" class="ur5_size1" ref="-90"/>
                <geom name="link5_wrist2" fromto="0 0 0.04 0 0 0.09465" size="0.045"/>
                <geom name="link5_wrist3" fromto="0 -0.03 0.09465 0 0.06 0.09465" size="0.045"/>

                <body name="link6" pos="0 0.0823 0.09465" quat="0.707106781 -0.707106781 0 0">
                  <!-- 0.1879 kg at c6 = (0, 0, -1.159) mm (UR) + gripper body 0.7 kg at (0, 0, 40) mm
                       (estimate); combined about the combined centre of mass -->
                  <inertial pos="0 0 0.031289" mass="0.8879" diaginertia="0.00117 0.00098 0.00089"/>
                  <joint name="wrist_3" class="ur5_size1"/>
                  <geom name="link6_flange" fromto="0 0 -0.012 0 0 0" size="0.0315"/>
                  <geom name="gripper_palm" type="box" pos="0 0 0.04" size="0.035 0.045 0.04"/>
                  <site name="flange" pos="0 0 0" size="0.005" rgba="1 0 0 1"/>
                  <!-- tcp: between the pad centres, 122 mm out of the flange -->
                  <site name="tcp" pos="0 0 0.122" size="0.004" rgba="0 1 0 1"/>

                  <!-- fingers: q = distance of each pad face from the centre plane (m); 0 = closed -->
                  <body name="finger_left" pos="0 0 0.08" childclass="ur5_finger">
                    <inertial pos="0 0.009 0.03" mass="0.1" diaginertia="3.4e-5 3.5e-5 5e-6"/>
                    <joint name="finger_left" type="slide" axis="0 1 0"/>
                    <geom name="finger_left_bar" pos="0 0.011 0.03" size="0.011 0.005 0.03"/>
                    <geom name="finger_left_pad" class="ur5_pad" pos="0 0.003 0.042" size="0.011 0.003 0.018"/>
                  </body>
                  <body name="finger_right" pos="0 0 0.08" childclass="ur5_finger">
                    <inertial pos="0 -0.009 0.03" mass="0.1" diaginertia="3.4e-5 3.5e-5 5e-6"/>
                    <joint name="finger_right" type="slide" axis="0 -1 0"/>
                    <geom name="finger_right_bar" pos="0 -0.011 0.03" size="0.011 0.005 0.03"/>
                    <geom name="finger_right_pad" class="ur5_pad" pos="0 -0.003 0.042" size="0.011 0.003 0.018"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="finger_left" body2="finger_right"/>
  </contact>

  <equality>
    <!-- the right finger mirrors the left one -->
    <joint name="finger_coupling" joint1="finger_right" joint2="finger_left" polycoef="0 1 0 0 0"/>
  </equality>

  <!-- position servos; ctrl in rad (m for the gripper), forcerange = UR5 joint torque limits (N m) -->
  <actuator>
    <position name="shoulder_pan" joint="shoulder_pan" kp="200000" ctrlrange="-6.2831853 6.2831853" forcerange="-150 150"/>
    <position name="shoulder_lift" joint="shoulder_lift" kp="200000" ctrlrange="-6.2831853 6.2831853" forcerange="-150 150"/>
    <position name="elbow" joint="elbow" kp="100000" ctrlrange="-6.2831853 6.2831853" forcerange="-150 150"/>
    <position name="wrist_1" joint="wrist_1" kp="10000" ctrlrange="-6.2831853 6.2831853" forcerange="-28 28"/>
    <position name="wrist_2" joint="wrist_2" kp="10000" ctrlrange="-6.2831853 6.2831853" forcerange="-28 28"/>
    <position name="wrist_3" joint="wrist_3" kp="10000" ctrlrange="-6.2831853 6.2831853" forcerange="-28 28"/>
    <!-- gripper: 2000 N/m, at most 100 N on the left finger (50 N per pad), estimate -->
    <position name="gripper" joint="finger_left" kp="2000" ctrlrange="0 0.0425" forcerange="-100 100"/>
  </actuator>

  <keyframe>
    <!-- qpos = qpos0 (home through the joints' ref); ctrl holds it, gripper closed -->
    <key name="home" ctrl="0 -1.5707963267948966 1.5707963267948966 -1.5707963267948966 -1.5707963267948966 0 0"/>
  </keyframe>

  <custom>
    <text name="teletwin_robot" data="ur5"/>
    <text name="teletwin_maker" data="Universal Robots UR5"/>
    <text name="teletwin_arm_joints" data="shoulder_pan shoulder_lift elbow wrist_1 wrist_2 wrist_3"/>
    <!-- UR5 data sheet: 180 deg/s on every joint -->
    <numeric name="teletwin_max_speed_deg_s" data="180 180 180 180 180 180"/>
    <!-- ESTIMATE: about 0.2 s to full speed (not published) -->
    <numeric name="teletwin_max_accel_deg_s2" data="900 900 900 900 900 900"/>
    <numeric name="teletwin_gripper_open_m" data="0.0425"/>
  </custom>
</mujoco>
