<!-- PICKUP with a wall between the stereo head and rock1: LOCATE must answer NOT-FOUND. -->
<mujoco model="occluded_rock">
  <include file="../../../mjcf/terrain.xml"/>
  <include file="../../../mjcf/jpl_robot.xml"/>
  <worldbody>
    <body name="rock1" pos="0.6 0 0.03">
      <freejoint name="rock1_free"/>
      <geom name="rock1_geom" class="world" type="box" size="0.03 0.025 0.03" density="2600"
            rgba="0.85 0.32 0.1 1"/>
    </body>
    <body name="wall">
      <geom name="wall_geom" type="box" pos="0.42 0.1 0.45" size="0.12 0.12 0.12"
            contype="0" conaffinity="0" rgba="0.4 0.4 0.45 1"/>
    </body>
  </worldbody>
</mujoco>
