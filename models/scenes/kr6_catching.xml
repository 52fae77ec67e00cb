<!--
  Seed 002 section 3.1: the virtual room of the catching simulation. "A right-angled parallelepiped
  which consists of a ground, a left wall and a right wall. The ceiling is left open. A wood texture
  was added on each face ... as well as the ball shadow." The room holds the ball, the two virtual
  hands and the KUKA KR6 "placed at the bottom of the virtual room", facing the user.

  Frames. MuJoCo's world is the KR6's base frame (z up, x toward the user): the robot file is
  included unchanged. The seed's frame (section 3.1: origin O at the middle of the floor, Z toward
  the user, Y up, X to the right as the user sees it) is the site `seed_frame`: O at world
  (2, 0, 0), X_seed = +y_world, Y_seed = +z_world, Z_seed = +x_world (quat 0.5 0.5 0.5 0.5, a turn
  of 120 deg about (1, 1, 1)). In the seed frame the robot base stands at (0, 0, -2), the room spans
  X -2..2 m, Z -3..3 m, the walls are 2.5 m high. The room's size is not in the text (chosen: a
  4 x 6 m room around the 2 x 2.5 m screen of section 2 and the KR6's 1.1 m reach).

  The ball (a tennis ball, ITF rules of tennis appendix I: 56.0-59.4 g, 6.54-6.86 cm; bounce
  135-147 cm from 254 cm, e = sqrt(1.41/2.54) = 0.745): a free body of 0.058 kg, radius 0.033 m.
  Its contacts (contype 2) are with the room only (contype/conaffinity 3), not with the robot or
  the hands: in the seed, catching and grasping are detection spheres, not contacts. Restitution
  by direct solref (stiffness 1e5 s^-2, damping 58 s^-1: damping ratio 0.092, e = 0.75 for a linear
  spring-damper; the measured value is in docs/SEED002.md), friction 0.6, rolling friction
  0.003 m (carpet-like floor, so a rolling ball comes to rest).

  The virtual hands: mocap bodies moved by the catching plugin from the operator's tracked hands,
  visual only and transparent here: teletwin's frames are drawn from qpos alone, which holds no
  mocap positions, so the plugin draws the hands as overlays where it has put them. Their detection
  spheres (and the gripper's) are plugin parameters, invisible as in the text; overlays show them.
-->
<mujoco model="kr6_catching">
  <include file="../robots/kr6.xml"/>

  <statistic center="1.5 0 0.8" extent="3.0"/>
  <visual>
    <headlight diffuse="0.5 0.5 0.5" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <global azimuth="200" elevation="-20" offwidth="1280" offheight="720"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.4 0.5 0.6" rgb2="0.1 0.1 0.15" width="512" height="3072"/>
    <!-- wood: a flat brown with random darker grain (MuJoCo's builtin textures have no wood) -->
    <texture name="wood" type="2d" builtin="flat" rgb1="0.62 0.43 0.25" mark="random" random="0.25"
             markrgb="0.45 0.30 0.16" width="512" height="512"/>
    <material name="wood_floor" texture="wood" texuniform="true" texrepeat="4 4" reflectance="0.05"/>
    <material name="wood_wall" texture="wood" texuniform="true" texrepeat="3 3"/>
    <material name="ball" rgba="0.85 0.95 0.2 1"/>
    <material name="hand" rgba="0.95 0.75 0.6 0"/>
  </asset>

  <worldbody>
    <light name="key" pos="2 0 4" dir="0 0 -1" directional="false" castshadow="true" diffuse="0.7 0.7 0.7"
           attenuation="1 0 0" cutoff="80"/>
    <light name="fill" pos="4 1 3" dir="-0.5 -0.2 -1" directional="true" diffuse="0.25 0.25 0.25" castshadow="false"/>

    <!-- the seed's frame (section 3.1) -->
    <site name="seed_frame" pos="2 0 0" quat="0.5 0.5 0.5 0.5" size="0.02" rgba="1 1 1 0"/>

    <!-- the ground and the two walls; no ceiling, no end walls -->
    <geom name="floor" type="plane" pos="2 0 0" size="3 2 0.05" material="wood_floor" contype="3" conaffinity="3"/>
    <geom name="wall_left" type="box" pos="2 -2.05 1.25" size="3 0.05 1.25" material="wood_wall" contype="3" conaffinity="3"/>
    <geom name="wall_right" type="box" pos="2 2.05 1.25" size="3 0.05 1.25" material="wood_wall" contype="3" conaffinity="3"/>

    <!-- the ball, at rest on the floor at the user's feet (seed frame (0.3, 0.033, 1.5)) -->
    <body name="ball" pos="3.5 0.3 0.033">
      <freejoint name="ball"/>
      <geom name="ball" type="sphere" size="0.033" mass="0.058" material="ball" contype="2" conaffinity="2"
            condim="6" friction="0.6 0.005 0.003" priority="1" solref="-100000 -58" solimp="0.95 0.99 0.001"/>
    </body>

    <!-- the virtual hands (section 3.2), moved by the plugin; seed frame (-+0.25, 1.0, 1.8) -->
    <body name="hand_left" mocap="true" pos="3.8 -0.25 1.0">
      <geom name="hand_left_palm" type="box" size="0.045 0.015 0.05" material="hand" contype="0" conaffinity="0"/>
      <geom name="hand_left_thumb" type="capsule" fromto="0 0.03 0 0 0.06 0.03" size="0.01" material="hand"
            contype="0" conaffinity="0"/>
    </body>
    <body name="hand_right" mocap="true" pos="3.8 0.25 1.0">
      <geom name="hand_right_palm" type="box" size="0.045 0.015 0.05" material="hand" contype="0" conaffinity="0"/>
      <geom name="hand_right_thumb" type="capsule" fromto="0 -0.03 0 0 -0.06 0.03" size="0.01" material="hand"
            contype="0" conaffinity="0"/>
    </body>

    <!-- the user's view (seed frame (0, 1.6, 2.8), looking along -Z) and a side view -->
    <camera name="user" pos="4.8 0 1.6" xyaxes="0 1 0 -0.3 0 1" fovy="55"/>
    <camera name="side" pos="1.4 -1.95 2.3" xyaxes="1 0 0 0 0.6 0.8" fovy="75"/>
  </worldbody>
</mujoco>
