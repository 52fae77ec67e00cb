<!-- Seed 001 pouring task (section 4, Fig. 8): the RV-2A, a table, a rack with two holes 200 mm apart
     (15.7 mm across, 75 mm deep) and two tubes 120 mm long. Tube A (free body, grasped by the
     gripper's finger pads with friction, never welded) holds the 11 mL of liquid; tube B stands in
     the other hole (static). The liquid itself is not a MuJoCo body: the seed 001 module's liquid
     model (src/seeds/seed001/pure/liquid.h) reads tube A's pose and adds the liquid's weight to tube A.

     Sizes (docs/SEED001.md, decision D8):
       - table top z = 0.15 m; rack 320 x 60 x 75 mm on it, top z = 0.225 m; holes at y = -0.10 (A)
         and +0.10 (B), x = 0.35, square section 15.7 mm (a round hole of 15.7 mm drawn as the
         square it inscribes; the tube touches the hole only at its flats).
       - tubes: 15.0 mm across (0.35 mm radial clearance in the 15.7 mm hole: the text gives both
         as 15.7, which would leave none), 120 mm long, round bottom (a capsule: test tubes have
         one, and it guides the tube into the hole); inner diameter 13 mm (1 mm wall), inner
         length 113.5 mm (the liquid model's cylinder).
       - a tube in its hole rests on the hole's bottom (the table), so its lip is 45 mm above the
         rack: z = 0.27 m. Tube A's lip is the frame `tubeA_lip`.
     Friction (MuJoCo takes the larger of two geoms' coefficients): glass 0.3, the rack 0.3, the
     gripper's rubber pads 1.5 (rv2a.xml): estimates of glass on plastic and on rubber.
     Tube A's mass: 12 g of glass (an estimate for a 15 mm test tube); the liquid (1 g/mL) is added
     as a force by the liquid model. -->
<mujoco model="rv2a_pouring">
  <include file="../robots/rv2a.xml"/>

  <statistic center="0.35 0 0.3" extent="0.7"/>
  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <global azimuth="120" elevation="-20" offwidth="1280" offheight="720"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.4 0.6 0.8" rgb2="0 0 0" width="512" height="3072"/>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" mark="edge"
             markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="floor" texture="floor" texuniform="true" texrepeat="5 5" reflectance="0.2"/>
    <material name="table" rgba="0.55 0.45 0.35 1"/>
    <material name="rack" rgba="0.85 0.85 0.9 1"/>
    <material name="glass" rgba="0.8 0.9 1.0 0.35"/>
  </asset>

  <default>
    <default class="rack">
      <geom type="box" material="rack" condim="3" friction="0.3 0.005 0.0001"/>
    </default>
  </default>

  <worldbody>
    <light name="key" pos="1 -1 3" dir="-0.3 0.3 -1" directional="true" castshadow="true"/>
    <light name="fill" pos="-1 1 2.5" dir="0.3 -0.3 -1" directional="true" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor"/>
    <camera name="pouring" pos="0.95 -0.35 0.55" xyaxes="0.35 0.94 0 -0.4 0.15 0.9" fovy="40"/>

    <!-- the table (the "ground" of the safety check: table top z = 0.15) -->
    <geom name="table" type="box" pos="0.40 0 0.075" size="0.20 0.35 0.075" material="table"/>

    <!-- the rack, x 0.32..0.38, y -0.16..0.16, z 0.15..0.225; holes of side s = 15.7 mm at
         (0.35, -0.10) and (0.35, +0.10) -->
    <body name="rack" pos="0.35 0 0.1875" childclass="rack">
      <geom name="rack_left" pos="0 -0.133925 0" size="0.03 0.026075 0.0375"/>
      <geom name="rack_middle" pos="0 0 0" size="0.03 0.09215 0.0375"/>
      <geom name="rack_right" pos="0 0.133925 0" size="0.03 0.026075 0.0375"/>
      <geom name="rack_a_front" pos="-0.018925 -0.1 0" size="0.011075 0.00785 0.0375"/>
      <geom name="rack_a_back" pos="0.018925 -0.1 0" size="0.011075 0.00785 0.0375"/>
      <geom name="rack_b_front" pos="-0.018925 0.1 0" size="0.011075 0.00785 0.0375"/>
      <geom name="rack_b_back" pos="0.018925 0.1 0" size="0.011075 0.00785 0.0375"/>
    </body>

    <!-- tube B, standing in hole B (static: the task never moves it) -->
    <body name="tubeB" pos="0.35 0.10 0.15">
      <geom name="tubeB_glass" type="capsule" fromto="0 0 0.0075 0 0 0.1125" size="0.0075" material="glass"/>
      <site name="tubeB_lip" pos="0 0 0.12" size="0.002" rgba="0 0 1 1"/>
    </body>

    <!-- tube A, free, resting in hole A; its frame: bottom of the glass at the origin, axis +z -->
    <body name="tubeA" pos="0.35 -0.10 0.15">
      <freejoint name="tubeA"/>
      <geom name="tubeA_glass" type="capsule" fromto="0 0 0.0075 0 0 0.1125" size="0.0075" material="glass"
            mass="0.012" condim="4" friction="0.3 0.005 0.0001" solimp="0.99 0.9999 0.0005" solref="0.002 1"/>
      <site name="tubeA_lip" pos="0 0 0.12" size="0.002" rgba="1 0 0 1"/>
    </body>
  </worldbody>
</mujoco>
