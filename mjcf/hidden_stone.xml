<!-- HIDDEN-STONE (scenario 4.6.3, anomalous): pickup.xml plus a flat stone the colour of the
     ground lying beside rock1, where the right finger comes down. The EYE, which finds rock1 by
     its colour, does not see it; the hand bumps onto it however well rock1 is located. -->
<mujoco model="hidden_stone">
  <include file="terrain.xml"/>
  <include file="jpl_robot.xml"/>
  <worldbody>
    <body name="rock1" pos="0.6 0 0.03">
      <freejoint name="rock1_free"/>
      <geom name="rock1_geom" class="world" type="box" size="0.03 0.025 0.03" density="2600"
            rgba="0.85 0.32 0.1 1"/>
    </body>
    <body name="stone1" pos="0.6 -0.075 0">
      <geom name="stone1_geom" class="world" type="box" pos="0 0 0.03" size="0.03 0.02 0.03"
            rgba="0.6 0.5 0.4 1"/>
    </body>
  </worldbody>
</mujoco>
