<!-- Seed 000 positioning task (section 4.2.1, Fig. 4.7): the RV-2A among obstacles with three
     target balls of radius 2 cm. The tcp must reach ball 1, 2, 3 in order; the clock runs from
     ball 1 to ball 3; any robot contact with a geom named obstacle* fails the trial. Obstacles are
     static boxes in the worldbody (the operator models read them from the model), the balls are
     visual only (contype 0). At home the tcp is at (0.35, 0, 0.57) pointing down.
     Positions (m): balls at tcp height 0.25..0.28, 0.43..0.50 m from J1 (inside the 621 mm
     wrist-centre reach with the tool pointing down); two pillars between the balls, 0.30 m high,
     so the tip must go over them; a low wall behind the balls that the wrist must not sweep. -->
<mujoco model="rv2a_positioning">
  <include file="../robots/rv2a.xml"/>

  <statistic center="0.35 0 0.3" extent="0.9"/>
  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <global azimuth="150" elevation="-25" offwidth="1280" offheight="720"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.4 0.6 0.8" rgb2="0 0 0" width="512" height="3072"/>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" mark="edge"
             markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="floor" texture="floor" texuniform="true" texrepeat="5 5" reflectance="0.2"/>
    <material name="obstacle" rgba="0.75 0.45 0.2 1"/>
    <material name="target" rgba="0.1 0.8 0.2 0.6"/>
  </asset>

  <worldbody>
    <light name="key" pos="1 -1 3" dir="-0.3 0.3 -1" directional="true" castshadow="true"/>
    <light name="fill" pos="-1 1 2.5" dir="0.3 -0.3 -1" directional="true" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor"/>

    <!-- obstacles: pillars between the balls and a low wall in front of them -->
    <geom name="obstacle_pillar_12" type="box" pos="0.46 0.13 0.15" size="0.04 0.03 0.15" material="obstacle"/>
    <geom name="obstacle_pillar_23" type="box" pos="0.46 -0.13 0.15" size="0.04 0.03 0.15" material="obstacle"/>
    <geom name="obstacle_wall" type="box" pos="0.62 0 0.09" size="0.02 0.30 0.09" material="obstacle"/>

    <!-- target balls, radius 2 cm (section 4.2.1), visual only -->
    <geom name="target1" type="sphere" pos="0.42 0.26 0.26" size="0.02" material="target" contype="0" conaffinity="0"/>
    <geom name="target2" type="sphere" pos="0.50 0.0 0.25" size="0.02" material="target" contype="0" conaffinity="0"/>
    <geom name="target3" type="sphere" pos="0.42 -0.26 0.26" size="0.02" material="target" contype="0" conaffinity="0"/>
  </worldbody>
</mujoco>
