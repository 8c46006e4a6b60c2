<mujoco model="m">
  <worldbody>
    <body name="a">
  </worldbody>
</mujoco>
