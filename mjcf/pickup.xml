<!-- PICKUP: one rock within reach on flat ground. -->
<mujoco model="pickup">
  <include file="terrain.xml"/>
  <include file="jpl_robot.xml"/>
  <worldbody>
    <!-- a 6 x 5 x 6 cm basalt-like rock (density 2600 kg/m^3: 0.47 kg), painted for vision -->
    <body name="rock1" pos="0.6 0 0.03">
      <freejoint name="rock1_free"/>
      <geom name="rock1_geom" class="world" type="box" size="0.03 0.025 0.03" density="2600"
            rgba="0.85 0.32 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
