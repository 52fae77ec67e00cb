<!-- Seed 003 task (a): simple grasping: grasp the cube, place it into the transparent box.
     The UR5 is mounted on the table: the table top is the plane z = 0 of the robot base frame.
     Cube: 5 cm, 0.1 kg, free joint; grasped physically by the pad friction (no weld).
     Cameras `side` and `top` as in seed 003 section II.A (two USB cameras, side and above). -->
<mujoco model="ur5_pick_place_a">
  <include file="../robots/ur5.xml"/>

  <statistic center="-0.45 0 0.2" extent="0.9"/>
  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <global azimuth="150" elevation="-25" offwidth="1280" offheight="720"/>
  </visual>

  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" width="300" height="300"/>
    <material name="floor" texture="floor" texuniform="true" texrepeat="5 5"/>
    <material name="glass" rgba="0.6 0.8 1.0 0.25"/>
  </asset>

  <worldbody>
    <light name="key" pos="1 -1 3" dir="-0.3 0.3 -1" directional="true"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="0 0 0.05" material="floor"/>
    <!-- table: top at z = 0 -->
    <geom name="table" type="box" pos="-0.35 0 -0.02" size="0.65 0.6 0.02" rgba="0.55 0.45 0.35 1"
          friction="0.6 0.005 0.0001"/>
    <camera name="side" pos="-0.45 -1.45 0.45" xyaxes="1 0 0 0 0.26 0.97" fovy="50"/>
    <camera name="top" pos="-0.45 0 1.5" xyaxes="1 0 0 0 1 0" fovy="55"/>

    <body name="cube" pos="-0.55 0.2 0.025">
      <freejoint name="cube"/>
      <geom name="cube" type="box" size="0.025 0.025 0.025" mass="0.1" rgba="0.85 0.2 0.2 1"
            condim="4" friction="1 0.02 0.001"/>
    </body>

    <!-- transparent box: interior 0.18 x 0.18 m, walls 0.06 m high, floor 0.01 m; the site
         `goal` is the interior volume (the cube centre must end inside it) -->
    <body name="box" pos="-0.5 -0.25 0">
      <geom name="box_floor" type="box" pos="0 0 0.005" size="0.1 0.1 0.005" material="glass"/>
      <geom name="box_wall_xp" type="box" pos="0.095 0 0.035" size="0.005 0.1 0.025" material="glass"/>
      <geom name="box_wall_xn" type="box" pos="-0.095 0 0.035" size="0.005 0.1 0.025" material="glass"/>
      <geom name="box_wall_yp" type="box" pos="0 0.095 0.035" size="0.09 0.005 0.025" material="glass"/>
      <geom name="box_wall_yn" type="box" pos="0 -0.095 0.035" size="0.09 0.005 0.025" material="glass"/>
      <site name="goal" type="box" pos="0 0 0.035" size="0.09 0.09 0.025" rgba="0 1 0 0.1"/>
    </body>
  </worldbody>

  <!-- WORKAROUND (models/robots/ur5.xml WIP): base is welded to the world, so MuJoCo does not
       filter its parent-child contacts; base_plate overlaps link1_shoulder (15.8 mm) and
       link2_shoulder (5 mm) at home and locks the shoulder pan. -->
  <contact>
    <exclude body1="base" body2="link1"/>
    <exclude body1="base" body2="link2"/>
  </contact>
</mujoco>
