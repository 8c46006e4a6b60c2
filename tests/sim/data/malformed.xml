<mujoco model="malformed">
  <worldbody>
    <geom type="plane" size="1 1 0.1"/>
    <body name="open">
  </worldbody>
</mujoco>
