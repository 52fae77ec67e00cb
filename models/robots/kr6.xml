<!--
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
<mujoco model="kr6">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.001"/>

  <default>
    <default class="kr6">
      <geom type="capsule" rgba="0.95 0.45 0.05 1" condim="3" friction="0.8 0.005 0.0001"/>
      <joint type="hinge" limited="true"/>
      <default class="kr6_main">
        <joint armature="0.5"/>
      </default>
      <default class="kr6_wrist">
        <joint armature="0.1"/>
      </default>
      <default class="kr6_pad">
        <geom type="box" rgba="0.15 0.15 0.15 1" condim="4" friction="1.5 0.02 0.001"
              solimp="0.95 0.99 0.001" solref="0.004 1"/>
      </default>
      <default class="kr6_finger">
        <geom type="box" rgba="0.3 0.3 0.32 1"/>
        <joint type="slide" range="0 0.05" damping="30" armature="0.01"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base" childclass="kr6">
      <!-- 15 kg estimate: base frame casting with A1 motor -->
      <inertial pos="0 0 0.09" mass="15" diaginertia="0.095 0.095 0.091"/>
      <geom name="base_foot" type="box" pos="0 0 0.01" size="0.15 0.15 0.01"/>
      <geom name="base_column" type="cylinder" fromto="0 0 0 0 0 0.2" size="0.11"/>

      <body name="link1">
        <!-- 14 kg estimate: carousel with A2, A3 motors; cylinder r 100 mm, h 300 mm -->
        <inertial pos="0.01 0 0.3" mass="14" diaginertia="0.14 0.14 0.07"/>
        <joint name="A1" class="kr6_main" axis="0 0 -1" range="-170 170" damping="8"/>
        <geom name="link1_carousel" type="cylinder" fromto="0 0 0.2 0 0 0.33" size="0.1"/>
        <geom name="link1_shoulder" type="cylinder" fromto="0.025 -0.1 0.4 0.025 0.09 0.4" size="0.08"/>

        <body name="link2" pos="0.025 0 0.4" euler="0 -90 0">
          <!-- 8 kg estimate: link arm 455 mm; rod r 60 mm -->
          <inertial pos="0.2 0 0" mass="8" diaginertia="0.0144 0.145 0.145"/>
          <joint name="A2" class="kr6_main" axis="0 1 0" range="-190 45" ref="-90" damping="14"/>
          <geom name="link2_arm" fromto="0.08 0 0 0.38 0 0" size="0.06"/>

          <body name="link3" pos="0.455 0 0" euler="0 90 0">
            <!-- 7 kg estimate: arm housing with A4..A6 motors; box 160 x 140 x 140 mm -->
            <inertial pos="0.03 0 0.025" mass="7" diaginertia="0.0229 0.0264 0.0264"/>
            <joint name="A3" class="kr6_main" axis="0 1 0" range="-120 156" ref="90" damping="6"/>
            <geom name="link3_hub" type="cylinder" fromto="0 -0.07 0 0 0.07 0" size="0.07"/>
            <geom name="link3_housing" type="box" pos="0.03 0 0.03" size="0.07 0.06 0.06"/>

            <body name="link4" pos="0.1 0 0.035">
              <!-- 4 kg estimate: arm (forearm) with wrist fork; cylinder r 50 mm, 300 mm -->
              <inertial pos="0.15 0 0" mass="4" diaginertia="0.005 0.0325 0.0325"/>
              <joint name="A4" class="kr6_wrist" axis="-1 0 0" range="-185 185" damping="1.5"/>
              <geom name="link4_arm" fromto="0.02 0 0 0.24 0 0" size="0.05"/>
              <geom name="link4_fork" type="box" pos="0.3 0 0" size="0.03 0.05 0.04"/>

              <body name="link5" pos="0.32 0 0" euler="0 90 0">
                <!-- 2 kg estimate: in-line wrist; cylinder r 40 mm, h 100 mm -->
                <inertial pos="0.02 0 0" mass="2" diaginertia="0.0016 0.0025 0.0025"/>
                <joint name="A5" class="kr6_wrist" axis="0 1 0" range="-120 120" ref="90" damping="1.5"/>
                <geom name="link5_hub" type="cylinder" fromto="0 -0.04 0 0 0.04 0" size="0.04"/>
                <geom name="link5_wrist" fromto="0 0 0 0.06 0 0" size="0.035"/>

                <!-- link6 frame = flange frame: base turned +90 deg about y at zero -->
                <body name="link6" pos="0.08 0 0" quat="0.7071067811865476 0 0.7071067811865476 0">
                  <!-- 1.2 kg estimate: flange 0.2 kg + gripper body 1.0 kg (box 80 x 140 x 80 mm) -->
                  <inertial pos="0 0 0.03267" mass="1.2" diaginertia="0.00249 0.00139 0.00217"/>
                  <joint name="A6" class="kr6_wrist" axis="0 0 -1" range="-350 350" damping="0.47"/>
                  <geom name="link6_flange" type="cylinder" fromto="0 0 -0.008 0 0 0" size="0.025"/>
                  <geom name="gripper_palm" type="box" pos="0 0 0.04" size="0.04 0.07 0.04"/>
                  <site name="flange" pos="0 0 0" size="0.005" rgba="1 0 0 1"/>
                  <!-- tcp: between the pad centres, 145 mm out of the flange -->
                  <site name="tcp" pos="0 0 0.145" size="0.004" rgba="0 1 0 1"/>

                  <!-- fingers: q = distance of each pad face from the centre plane (m); 0 = closed -->
                  <body name="finger_left" pos="0 0 0.08" childclass="kr6_finger">
                    <inertial pos="0 0.01 0.045" mass="0.1" diaginertia="7e-5 7.5e-5 1e-5"/>
                    <joint name="finger_left" axis="0 1 0"/>
                    <geom name="finger_left_bar" pos="0 0.012 0.045" size="0.015 0.006 0.045"/>
                    <geom name="finger_left_pad" class="kr6_pad" pos="0 0.003 0.065" size="0.015 0.003 0.025"/>
                  </body>
                  <body name="finger_right" pos="0 0 0.08" childclass="kr6_finger">
                    <inertial pos="0 -0.01 0.045" mass="0.1" diaginertia="7e-5 7.5e-5 1e-5"/>
                    <joint name="finger_right" axis="0 -1 0"/>
                    <geom name="finger_right_bar" pos="0 -0.012 0.045" size="0.015 0.006 0.045"/>
                    <geom name="finger_right_pad" class="kr6_pad" pos="0 -0.003 0.065" size="0.015 0.003 0.025"/>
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

  <!-- position servos; ctrl in rad (m for the gripper), forcerange = estimated torque limits (N m) -->
  <actuator>
    <position name="A1" joint="A1" kp="200000" ctrlrange="-2.9670597 2.9670597" forcerange="-200 200"/>
    <position name="A2" joint="A2" kp="200000" ctrlrange="-3.3161256 0.7853982" forcerange="-300 300"/>
    <position name="A3" joint="A3" kp="200000" ctrlrange="-2.0943951 2.7227136" forcerange="-150 150"/>
    <position name="A4" joint="A4" kp="20000" ctrlrange="-3.2288591 3.2288591" forcerange="-40 40"/>
    <position name="A5" joint="A5" kp="20000" ctrlrange="-2.0943951 2.0943951" forcerange="-40 40"/>
    <position name="A6" joint="A6" kp="5000" ctrlrange="-6.1086524 6.1086524" forcerange="-20 20"/>
    <!-- gripper: 2000 N/m, at most 80 N on the left finger (40 N per pad), estimate -->
    <position name="gripper" joint="finger_left" kp="2000" ctrlrange="0 0.05" forcerange="-80 80"/>
  </actuator>

  <keyframe>
    <!-- qpos = qpos0 (home through the joints' ref); ctrl holds it, gripper closed -->
    <key name="home" ctrl="0 -1.5707963267948966 1.5707963267948966 0 1.5707963267948966 0 0"/>
  </keyframe>

  <custom>
    <text name="teletwin_robot" data="kr6"/>
    <text name="teletwin_maker" data="KUKA KR 6 R900 sixx"/>
    <text name="teletwin_arm_joints" data="A1 A2 A3 A4 A5 A6"/>
    <!-- KUKA data sheet, KR 6 R900 sixx -->
    <numeric name="teletwin_max_speed_deg_s" data="360 300 360 381 388 615"/>
    <!-- ESTIMATE: about 0.2 s to full speed (not published) -->
    <numeric name="teletwin_max_accel_deg_s2" data="1800 1500 1800 1905 1940 3075"/>
    <numeric name="teletwin_gripper_open_m" data="0.05"/>
  </custom>
</mujoco>
