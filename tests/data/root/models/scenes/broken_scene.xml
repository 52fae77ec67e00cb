<mujoco model="broken">
  <worldbody>
    <body name="b">
      <geom type="sphere" size="0.1"/>
      <joint name="j" type="hinge" axis="0 0 1"/>
    </body>
  </worldbody>
  <actuator>
    <position name="a" joint="no_such_joint"/>
  </actuator>
</mujoco>
