<!-- a two-joint planar test arm with the teletwin metadata block; used by the twin and scenario tests -->
<mujoco model="testarm">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.001"/>
  <custom>
    <text name="teletwin_robot" data="testarm"/>
    <text name="teletwin_maker" data="teletwin test arm"/>
    <text name="teletwin_arm_joints" data="J1 J2"/>
    <numeric name="teletwin_max_speed_deg_s" data="90 120"/>
    <numeric name="teletwin_max_accel_deg_s2" data="360 480"/>
  </custom>
  <default>
    <joint damping="2" armature="0.05"/>
    <position kp="400"/>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0">
      <geom type="cylinder" size="0.05 0.05" pos="0 0 0.05"/>
      <body name="link1" pos="0 0 0.1">
        <joint name="J1" type="hinge" axis="0 0 1" range="-170 170"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" mass="2"/>
        <body name="link2" pos="0.3 0 0">
          <joint name="J2" type="hinge" axis="0 0 1" range="-120 120"/>
          <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.025" mass="1"/>
          <site name="flange" pos="0.25 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="J1" joint="J1" forcerange="-80 80"/>
    <position name="J2" joint="J2" forcerange="-40 40"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0 0.5235987755982988" ctrl="0 0.5235987755982988"/>
  </keyframe>
</mujoco>
