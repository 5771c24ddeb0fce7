<!--
  tidyscene's mobile manipulator, written for the tidy-up simulation (docs/sim.md).

  A round holonomic base (planar x, y, yaw joints: the base drives in any direction, as a robot on
  omni wheels does), a mast with a lift carriage, a telescoping arm that reaches forward, and a
  two-finger gripper hanging from the arm's end. Every joint has a range and a position servo;
  the reach envelope that planning uses is read off this file (tidyscene.sim.robot), not
  restated elsewhere.

  Size, against real mobile manipulators: the base is 0.36 m across (Hello Robot Stretch's is
  0.34 x 0.33 m, a TurtleBot 2's 0.35 m; Fetch's 0.56 m), and with the arm retracted the hand
  hangs over the base centre, inside the base's circle, so the robot needs a 0.36 m wide
  passage plus clearance. The mast stands at the back of the base; the telescoping arm reaches
  1.04 m from the base centre (Stretch: 0.52 m of telescope beyond its side, Fetch about 1.1 m
  from its shoulder); the lift goes from the floor to 2.0 m (Stretch's from 0.2 to 1.1 m:
  ours also reaches wall cabinets).

  Collision classes (contype / conaffinity bits): 1 = static house, 2 = carriable objects,
  4 = robot. The robot touches the house but not the objects: a grasp is a weld constraint,
  switched on when the gripper is at the object (as in Habitat's rearrangement tasks).
-->
<mujoco model="tidyscene-mobile-manipulator">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.005" integrator="implicitfast"/>

  <default>
    <default class="robot">
      <geom contype="4" conaffinity="1" condim="3" friction="0.8 0.02 0.001"/>
      <joint armature="0.05"/>
      <default class="shell">
        <geom rgba="0.93 0.93 0.95 1"/>
      </default>
      <default class="accent">
        <geom rgba="0.16 0.45 0.85 1"/>
      </default>
      <default class="finger">
        <geom rgba="0.2 0.2 0.22 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base" pos="0 0 0" childclass="robot">
      <joint name="base_x" type="slide" axis="1 0 0" damping="5"/>
      <joint name="base_y" type="slide" axis="0 1 0" damping="5"/>
      <joint name="base_yaw" type="hinge" axis="0 0 1" damping="2"/>
      <geom name="base" class="shell" type="cylinder" size="0.18 0.11" pos="0 0 0.13" mass="30"/>
      <geom name="bumper" class="accent" type="cylinder" size="0.185 0.02" pos="0 0 0.05" mass="1"/>
      <geom name="heading" class="accent" type="box" size="0.03 0.03 0.005" pos="0.13 0 0.245"
            mass="0.1"/>
      <geom name="mast" class="shell" type="box" size="0.04 0.05 1.1" pos="-0.12 0 1.34" mass="4"/>
      <!-- a camera that follows the base from behind and above, keeping its world heading -->
      <camera name="follow" mode="track" pos="0 -1.9 3.3" xyaxes="1 0 0 0 0.866 0.5" fovy="55"/>
      <body name="carriage" pos="-0.12 0 0.12" gravcomp="1">
        <joint name="lift" type="slide" axis="0 0 1" range="0 2.0" damping="20"/>
        <geom name="carriage" class="accent" type="box" size="0.07 0.07 0.05" mass="2"/>
        <body name="arm" pos="0.07 0 0" gravcomp="1">
          <joint name="arm_ext" type="slide" axis="1 0 0" range="0 1.04" damping="10"/>
          <geom name="arm" class="shell" type="box" size="0.05 0.03 0.025" pos="0 0 0"
                mass="1"/>
          <body name="wrist" pos="0.05 0 0" gravcomp="1">
            <geom name="wrist" class="accent" type="cylinder" size="0.03 0.025" pos="0 0 -0.025"
                  mass="0.3"/>
            <body name="palm" pos="0 0 -0.055" gravcomp="1">
              <!-- wrist: 0 = fingers close along the arm (a hand 6 cm wide sideways, that slips
                   between neighbouring furniture), +-pi/2 = across it (a hand 6 cm deep, for
                   shallow cabinets); the half turn between lets the fingers close square on
                   an object's faces and put it down square to a shelf from any side.
                   A long-stroke parallel gripper: each finger rides on a rail that slides out
                   of a 12 cm palm, so the hand is only as long as its fingers are open (up to
                   0.34 m across the fingers' outer faces, 0.30 m between them) and fits into
                   a cabinet's corner beside a small object -->
              <joint name="wrist" type="hinge" axis="0 0 1" range="-1.671 1.671" damping="1"/>
              <geom name="palm" class="shell" type="box" size="0.06 0.03 0.012" mass="0.3"/>
              <site name="grip" pos="0 0 -0.08" size="0.012" rgba="1 0.3 0.2 0.6"/>
              <body name="finger_l" pos="0.16 0 0" gravcomp="1">
                <joint name="finger_l" type="slide" axis="-1 0 0" range="0 0.15" damping="2"/>
                <geom name="finger_l" class="finger" type="box" size="0.008 0.02 0.045"
                      pos="0 0 -0.05" mass="0.05"/>
                <geom name="rail_l" class="shell" type="box" size="0.05 0.012 0.008"
                      pos="-0.05 0 0" mass="0.02"/>
              </body>
              <body name="finger_r" pos="-0.16 0 0" gravcomp="1">
                <joint name="finger_r" type="slide" axis="1 0 0" range="0 0.15" damping="2"/>
                <geom name="finger_r" class="finger" type="box" size="0.008 0.02 0.045"
                      pos="0 0 -0.05" mass="0.05"/>
                <geom name="rail_r" class="shell" type="box" size="0.05 0.012 0.008"
                      pos="0.05 0 0" mass="0.02"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Position servos (kp, and kv for damping: implicitfast integrates it stably). -->
  <actuator>
    <position name="base_x" joint="base_x" kp="20000" kv="2000" ctrlrange="-1000 1000"/>
    <position name="base_y" joint="base_y" kp="20000" kv="2000" ctrlrange="-1000 1000"/>
    <position name="base_yaw" joint="base_yaw" kp="3000" kv="300" ctrlrange="-1000 1000"/>
    <position name="lift" joint="lift" kp="6000" kv="400" ctrlrange="0 2.0"/>
    <position name="arm_ext" joint="arm_ext" kp="3000" kv="150" ctrlrange="0 1.04"/>
    <position name="wrist" joint="wrist" kp="200" kv="20" ctrlrange="-1.671 1.671"/>
    <position name="finger_l" joint="finger_l" kp="300" kv="10" ctrlrange="0 0.15"/>
    <position name="finger_r" joint="finger_r" kp="300" kv="10" ctrlrange="0 0.15"/>
  </actuator>
</mujoco>
