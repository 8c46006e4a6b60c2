<!-- CLUTTER: a rock, and a boulder (obstacle1) in the arm's path from its home pose. -->
<mujoco model="clutter">
  <include file="terrain.xml"/>
  <include file="jpl_robot.xml"/>
  <worldbody>
    <body name="rock1" pos="0.6 0 0.03">
      <freejoint name="rock1_free"/>
      <geom name="rock1_geom" class="world" type="box" size="0.03 0.025 0.03" density="2600"
            rgba="0.85 0.32 0.1 1"/>
    </body>
    <!-- a fixed boulder between the home pose and the rock -->
    <body name="obstacle1" pos="0.45 -0.3 0">
      <geom name="obstacle1_geom" class="world" type="box" pos="0 0 0.25" size="0.08 0.08 0.25"
            rgba="0.45 0.42 0.4 1"/>
    </body>
  </worldbody>
</mujoco>
