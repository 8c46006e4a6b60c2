<mujoco model="bad_attribute">
  <include file="../../../mjcf/terrain.xml"/>
  <worldbody>
    <geom type="box" sise="1 1 1"/>
  </worldbody>
</mujoco>
