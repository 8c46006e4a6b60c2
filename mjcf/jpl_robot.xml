<!--
  The JPL breadboard robot (Srinivas 1977, chapter 2): a vehicle carrying a Scheinman
  (Stanford) arm with a parallel-jaw hand and a pan/tilt stereo head. Included by the scenes
  (pickup.xml, collect.xml, clutter.xml); the names code relies on are listed in README.md.

  Robot coordinates = world coordinates: the vehicle does not move in the manipulation study,
  the waist axis is the z axis, x points forward, z up, the ground is z = 0.

  Hand conventions (thesis Fig 3.5): in the frame of site grasp_site, x is the approach vector
  (along the fingers), y the sliding vector (the finger motion axis); the *left* finger lies
  in the +y direction.
-->
<mujoco model="jpl_robot">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="Euler" cone="elliptic"/>
  <size nconmax="200" njmax="600"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality offsamples="0" shadowsize="2048"/>
    <map znear="0.02" zfar="20"/>
  </visual>

  <!-- home pose: waist shoulder boom wrist_roll wrist_pitch hand_roll finger_left finger_right
       (rad, boom and fingers in m). The arm is swung out of the stereo head's view. -->
  <custom>
    <numeric name="home_pose" data="-1.3 -0.35 0.05 0 1.2 0 0.06 0.06"/>
  </custom>

  <default>
    <!-- arm links: collide with the world (ground, rocks, stations), not with each other
         or with the vehicle -->
    <default class="arm">
      <geom contype="2" conaffinity="1" condim="4" friction="1 0.005 0.0001"
            solref="0.005 1" rgba="0.75 0.75 0.78 1"/>
      <joint armature="0.05" damping="2"/>
    </default>
    <default class="finger">
      <geom contype="2" conaffinity="1" condim="4" friction="1.5 0.01 0.0001"
            solref="0.005 1" rgba="0.25 0.25 0.28 1"/>
      <joint type="slide" armature="0.01" damping="8" range="0.002 0.065"/>
      <site type="box" rgba="0.1 0.9 0.1 0.3" group="4"/>
    </default>
    <default class="vehicle">
      <geom contype="4" conaffinity="1" rgba="0.55 0.5 0.42 1"/>
    </default>
    <default class="head">
      <geom contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1"/>
      <joint armature="0.01" damping="1"/>
    </default>
  </default>

  <worldbody>
    <!-- the vehicle: static; wheels as geometry only -->
    <body name="vehicle">
      <geom name="chassis" class="vehicle" type="box" pos="-0.3 0 0.25" size="0.5 0.4 0.1"/>
      <geom name="wheel_fl" class="vehicle" type="cylinder" pos="0.1 0.46 0.15" size="0.15 0.05"
            zaxis="0 1 0" rgba="0.12 0.12 0.12 1"/>
      <geom name="wheel_fr" class="vehicle" type="cylinder" pos="0.1 -0.46 0.15" size="0.15 0.05"
            zaxis="0 1 0" rgba="0.12 0.12 0.12 1"/>
      <geom name="wheel_rl" class="vehicle" type="cylinder" pos="-0.7 0.46 0.15" size="0.15 0.05"
            zaxis="0 1 0" rgba="0.12 0.12 0.12 1"/>
      <geom name="wheel_rr" class="vehicle" type="cylinder" pos="-0.7 -0.46 0.15" size="0.15 0.05"
            zaxis="0 1 0" rgba="0.12 0.12 0.12 1"/>
      <geom name="mast" class="vehicle" type="cylinder" fromto="0.05 0.35 0.35 0.05 0.35 1.1"
            size="0.025"/>

      <!-- pan/tilt head with the stereo pair (10 cm baseline) and the laser rangefinder;
           at zero pan and tilt the pair looks at the workspace in front of the arm -->
      <body name="head_pan" pos="0.05 0.35 1.15" euler="0 0 -0.567">
        <joint name="head_pan" class="head" axis="0 0 1" range="-1.5 1.5"/>
        <geom class="head" type="cylinder" size="0.03 0.03"/>
        <body name="head_tilt" pos="0 0 0.05">
          <joint name="head_tilt" class="head" axis="0 1 0" range="-0.8 0.8"/>
          <geom class="head" type="box" size="0.05 0.1 0.035"/>
          <camera name="eye_left" pos="0.055 0.05 0" xyaxes="0 -1 0 0.864 0 0.503" fovy="45"/>
          <camera name="eye_right" pos="0.055 -0.05 0" xyaxes="0 -1 0 0.864 0 0.503" fovy="45"/>
          <site name="rangefinder_site" pos="0.055 0 0" zaxis="0.503 0 -0.864" size="0.005"
                rgba="1 0 0 0.5" group="4"/>
        </body>
      </body>

      <!-- the arm: waist, shoulder, prismatic boom, three-axis wrist (Stanford/Scheinman) -->
      <body name="arm_base" pos="0 0 0.35">
        <geom name="pedestal" class="vehicle" type="cylinder" size="0.1 0.02" pos="0 0 0.02"/>
        <body name="waist_link" pos="0 0 0.04">
          <inertial pos="0 0 0.15" mass="6" diaginertia="0.08 0.08 0.02"/>
          <joint name="waist" class="arm" axis="0 0 1" range="-3.1 3.1" damping="40"/>
          <geom class="arm" type="cylinder" fromto="0 0 0 0 0 0.26" size="0.06"/>
          <body name="shoulder_link" pos="0 0 0.31">
            <inertial pos="0 0 0" mass="3" diaginertia="0.02 0.02 0.02"/>
            <joint name="shoulder" class="arm" axis="0 1 0" range="-1.4 1.5" damping="40"/>
            <geom class="arm" type="box" size="0.07 0.08 0.07" rgba="0.55 0.55 0.6 1"/>
            <body name="boom_link">
              <inertial pos="0.05 0 0" mass="2.5" diaginertia="0.003 0.08 0.08"/>
              <joint name="boom" class="arm" type="slide" axis="1 0 0" range="0 0.6" damping="60"/>
              <geom class="arm" type="box" pos="0.05 0 0" size="0.3 0.03 0.03"/>
              <body name="wrist_roll_link" pos="0.35 0 0">
                <inertial pos="0 0 0" mass="0.6" diaginertia="0.001 0.001 0.001"/>
                <joint name="wrist_roll" class="arm" axis="1 0 0" range="-3.1 3.1"/>
                <geom class="arm" type="cylinder" fromto="-0.03 0 0 0.01 0 0" size="0.04"/>
                <body name="wrist_pitch_link">
                  <inertial pos="0 0 0" mass="0.4" diaginertia="0.0006 0.0006 0.0006"/>
                  <joint name="wrist_pitch" class="arm" axis="0 1 0" range="-2.2 2.2"/>
                  <geom class="arm" type="sphere" size="0.035"/>
                  <body name="hand">
                    <inertial pos="0.05 0 0" mass="0.4" diaginertia="0.0008 0.0005 0.0008"/>
                    <joint name="hand_roll" class="arm" axis="1 0 0" range="-3.1 3.1"/>
                    <geom class="arm" type="cylinder" fromto="0 0 0 0.04 0 0" size="0.025"/>
                    <geom name="palm" class="arm" type="box" pos="0.0525 0 0" size="0.0125 0.08 0.03"/>
                    <site name="palm_site" type="box" pos="0.066 0 0" size="0.003 0.08 0.03"
                          rgba="0.9 0.9 0.1 0.3" group="4"/>
                    <site name="grasp_site" pos="0.12 0 0" size="0.006" rgba="0 0.4 1 0.6"
                          group="4"/>
                    <body name="finger_left" pos="0.065 0 0">
                      <inertial pos="0.04 0.006 0" mass="0.05" diaginertia="1e-5 1e-5 1e-5"/>
                      <joint name="finger_left" class="finger" axis="0 1 0"/>
                      <geom name="pad_left" class="finger" type="box" pos="0.04 0.006 0"
                            size="0.04 0.006 0.015"/>
                      <site name="touch_left_site" class="finger" pos="0.0375 0.003 0"
                            size="0.0385 0.0065 0.017"/>
                    </body>
                    <body name="finger_right" pos="0.065 0 0">
                      <inertial pos="0.04 -0.006 0" mass="0.05" diaginertia="1e-5 1e-5 1e-5"/>
                      <joint name="finger_right" class="finger" axis="0 -1 0"/>
                      <geom name="pad_right" class="finger" type="box" pos="0.04 -0.006 0"
                            size="0.04 0.006 0.015"/>
                      <site name="touch_right_site" class="finger" pos="0.0375 -0.003 0"
                            size="0.0385 0.0065 0.017"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- position servos with force limits: a blocked motion saturates -->
  <actuator>
    <position name="waist_servo" joint="waist" kp="3000" forcerange="-80 80"/>
    <position name="shoulder_servo" joint="shoulder" kp="4000" forcerange="-80 80"/>
    <position name="boom_servo" joint="boom" kp="4000" forcerange="-120 120"/>
    <position name="wrist_roll_servo" joint="wrist_roll" kp="300" forcerange="-15 15"/>
    <position name="wrist_pitch_servo" joint="wrist_pitch" kp="300" forcerange="-15 15"/>
    <position name="hand_roll_servo" joint="hand_roll" kp="150" forcerange="-8 8"/>
    <position name="finger_left_servo" joint="finger_left" kp="400" forcerange="-15 15"/>
    <position name="finger_right_servo" joint="finger_right" kp="400" forcerange="-15 15"/>
    <position name="head_pan_servo" joint="head_pan" kp="50" forcerange="-10 10"/>
    <position name="head_tilt_servo" joint="head_tilt" kp="50" forcerange="-10 10"/>
  </actuator>

  <sensor>
    <!-- potentiometers -->
    <jointpos name="pot_waist" joint="waist"/>
    <jointpos name="pot_shoulder" joint="shoulder"/>
    <jointpos name="pot_boom" joint="boom"/>
    <jointpos name="pot_wrist_roll" joint="wrist_roll"/>
    <jointpos name="pot_wrist_pitch" joint="wrist_pitch"/>
    <jointpos name="pot_hand_roll" joint="hand_roll"/>
    <jointpos name="pot_finger_left" joint="finger_left"/>
    <jointpos name="pot_finger_right" joint="finger_right"/>
    <!-- touch sensors on the inner finger pads -->
    <touch name="touch_left" site="touch_left_site"/>
    <touch name="touch_right" site="touch_right_site"/>
    <!-- laser rangefinder along the head's line of sight -->
    <rangefinder name="laser_range" site="rangefinder_site"/>
  </sensor>
</mujoco>
