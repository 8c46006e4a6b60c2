<!-- COLLECT: a rock, a viewing-table station (station1) and a sample-container station
     (station2). A station's site marks where an object is put down; its size (the radius)
     is the STATION-TOLERANCE-LIMIT. -->
<mujoco model="collect">
  <include file="terrain.xml"/>
  <include file="jpl_robot.xml"/>
  <worldbody>
    <body name="rock1" pos="0.6 0 0.03">
      <freejoint name="rock1_free"/>
      <geom name="rock1_geom" class="world" type="box" size="0.03 0.025 0.03" density="2600"
            rgba="0.85 0.32 0.1 1"/>
    </body>
    <!-- viewing table: 30 x 30 cm top at 20 cm -->
    <body name="station1" pos="0.45 -0.45 0">
      <geom name="station1_top" class="world" type="box" pos="0 0 0.19" size="0.15 0.15 0.01"
            rgba="0.85 0.85 0.82 1"/>
      <geom class="world" type="cylinder" fromto="0 0 0 0 0 0.18" size="0.03"
            rgba="0.4 0.4 0.4 1"/>
      <site name="station1_site" pos="0 0 0.2" size="0.05" type="cylinder" rgba="0 0.6 0 0.3"
            group="4"/>
    </body>
    <!-- sample container: an open tray, inside 16 x 16 cm, floor at 2 cm, walls 4 cm above it -->
    <body name="station2" pos="0.3 0.55 0">
      <geom class="world" type="box" pos="0 0 0.01" size="0.09 0.09 0.01" rgba="0.2 0.35 0.6 1"/>
      <geom class="world" type="box" pos="0.085 0 0.04" size="0.005 0.09 0.02"
            rgba="0.2 0.35 0.6 1"/>
      <geom class="world" type="box" pos="-0.085 0 0.04" size="0.005 0.09 0.02"
            rgba="0.2 0.35 0.6 1"/>
      <geom class="world" type="box" pos="0 0.085 0.04" size="0.08 0.005 0.02"
            rgba="0.2 0.35 0.6 1"/>
      <geom class="world" type="box" pos="0 -0.085 0.04" size="0.08 0.005 0.02"
            rgba="0.2 0.35 0.6 1"/>
      <site name="station2_site" pos="0 0 0.02" size="0.06" type="cylinder" rgba="0 0.6 0 0.3"
            group="4"/>
    </body>
  </worldbody>
</mujoco>
