<robot name="zero_box">
  <!-- sound URDF, but MuJoCo refuses a box geom of zero size -->
  <link name="base_link"><collision><geometry><box size="0 0 0"/></geometry></collision></link>
</robot>
