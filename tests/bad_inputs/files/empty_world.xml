<mujoco model="m">
  <worldbody/>
</mujoco>
