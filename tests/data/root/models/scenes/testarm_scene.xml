<mujoco model="testarm_scene">
  <include file="../robots/testarm.xml"/>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="2 2 0.1"/>
  </worldbody>
</mujoco>
