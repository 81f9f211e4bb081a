<!--
  Mitsubishi PA10-6C with an ATI Mini45 wrist F/T sensor and the hands-on handle
  of Castillo-Cruces & Wahrburg (2009), Fig. 1. Sources and choices: models/README.md.

  Every link body's frame IS its standard-DH frame i, so the published centre of
  mass and inertia (given in DH frame i) go in unchanged and the `flange` site is
  DH frame 6. Joint i turns about z_{i-1}; its axis and anchor below are z_{i-1}
  expressed in frame i at q = 0:  axis = Rx(-alpha) e_z,
  anchor = -(a, d sin(alpha), d cos(alpha)).
  The tool in the handle's socket comes from `tool.xml`: on disk the bare handle;
  vfsim substitutes models/tools/<name>.xml through MuJoCo's virtual file system.
-->
<mujoco model="pa10_6c">
  <compiler angle="degree" autolimits="true"/>
  <!-- 1538 Hz: the PA10 servo driver's joint-velocity loop (Sec. 5). -->
  <option timestep="0.000650195058517555" integrator="Euler" gravity="0 0 -9.81"/>
  <!-- No contacts (free space) and at most 6 friction + 6 limit rows: the
       automatic 10 MB stack per mjData was ~1000x what a run uses, and
       clearing it dominated start-up and contended across sweep threads.
       Peak use is measured in tests/sim/closed_loop_test.cc. -->
  <size njmax="64" nconmax="8" nstack="65536"/>

  <default>
    <joint type="hinge" limited="true"/>
    <geom contype="0" conaffinity="0" density="0"/>
    <default class="arm">
      <geom rgba="0.92 0.92 0.90 1"/>
    </default>
    <default class="motor">
      <geom rgba="0.15 0.35 0.75 1"/>
    </default>
  </default>

  <custom>
    <!-- Joint speed limits S1..W2 (rad/s), same source as the DH table. -->
    <numeric name="joint_speed_limit" data="1 1 2 6.283185307 6.283185307 6.283185307"/>
  </custom>

  <!-- The look (sim/README.md has the measurements): vfsim renders without
       shadows, reflections or multisampling by default, as under llvmpipe each
       costs more than the rest of a frame; the lights and the floor still
       cast and reflect when a renderer asks for it, into a 2048 shadow map
       (MuJoCo's 4096 doubles a shadowed frame's time). -->
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality offsamples="0" shadowsize="2048"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.35 0.35 0.35" specular="0.1 0.1 0.1"/>
  </visual>

  <asset>
    <material name="floor" rgba="0.42 0.43 0.45 1" reflectance="0.05"/>
    <material name="mat" rgba="0.26 0.28 0.31 1"/>
    <material name="wall" rgba="0.78 0.80 0.82 1"/>
  </asset>

  <worldbody>
    <light pos="1 -1 3" dir="-0.3 0.3 -1" diffuse="0.8 0.8 0.8"/>
    <light pos="-1 1 3" dir="0.3 -0.3 -1" diffuse="0.4 0.4 0.4" castshadow="false"/>
    <!-- The lab, in plain colours: textures are what software GL pays most
         for (sim/README.md). A floor, a mat under the robot, two walls. -->
    <!-- The floor is drawn as a grid of its third size: 10 cm (1 cm took 40 % of a frame). -->
    <geom name="floor" type="plane" size="3 3 0.1" material="floor"/>
    <geom name="mat" type="box" pos="0.3 0 0.001" size="0.8 0.8 0.001" material="mat"/>
    <geom name="wall_back" type="box" pos="-1.5 0 1.25" size="0.02 3 1.25" material="wall"/>
    <geom name="wall_left" type="box" pos="0 1.8 1.25" size="3 0.02 1.25" material="wall"/>
    <!-- Named views: the set-up (Fig. 1), the translational task (Fig. 4),
         the pivot (Fig. 9), and a side view. -->
    <camera name="overview" pos="1.700 -1.500 1.200" xyaxes="0.7433 0.6690 0 -0.2330 0.2589 0.9374"/>
    <camera name="side" pos="0.450 -2.100 0.550" xyaxes="1 0 0 0 0.0238 0.9997"/>
    <camera name="translational" pos="1.250 -0.600 0.800" xyaxes="0.6671 0.7450 0 -0.2214 0.1983 0.9548"/>
    <camera name="pivot" pos="1.150 -0.550 0.750" xyaxes="0.6508 0.7593 0 -0.2828 0.2424 0.9281"/>
    <!-- Link 0, the fixed base: the world origin is the robot base (DH frame 0). -->
    <geom name="base" class="arm" type="cylinder" fromto="0 0 0 0 0 0.12" size="0.10"/>

    <!-- S1: theta = q1, d = 0.317, a = 0, alpha = -90 -->
    <body name="link1" pos="0 0 0.317" quat="0.707106781 -0.707106781 0 0">
      <joint name="S1" axis="0 -1 0" pos="0 0.317 0" range="-177 177"
             armature="0.35" damping="11.16" frictionloss="13.34"/>
      <inertial pos="0 0.117 0" mass="9.29" fullinertia="0.13076 0.10682 0.05280 0 0 0"/>
      <geom class="arm" type="cylinder" fromto="0 0.197 0 0 0.02 0" size="0.085"/>
      <geom class="motor" type="cylinder" fromto="0 0 -0.10 0 0 0.10" size="0.075"/>

      <!-- S2: theta = q2 - 90, d = 0, a = 0.450, alpha = 0 -->
      <body name="link2" pos="0 -0.45 0" quat="0.707106781 0 0 -0.707106781">
        <joint name="S2" axis="0 0 1" pos="-0.45 0 0" range="-64 124"
               armature="0.35" damping="14.70" frictionloss="23.14"/>
        <inertial pos="-0.321 -0.030 0" mass="12.43"
                  fullinertia="0.06410 0.37828 0.37582 -0.0201 -0.00088 -0.0003"/>
        <geom class="arm" type="capsule" fromto="-0.40 0 0 -0.05 0 0" size="0.065"/>

        <!-- E1: theta = q3 + 90, d = 0, a = 0, alpha = +90 -->
        <body name="link3" quat="0.5 0.5 0.5 0.5">
          <joint name="E1" axis="0 1 0" pos="0 0 0" range="-107 158"
                 armature="0.20" damping="9.39" frictionloss="10.89"/>
          <inertial pos="0 0 0.0485" mass="4.86" fullinertia="0.05986 0.00837 0.05773 0 0 0.0018"/>
          <geom class="motor" type="cylinder" fromto="0 -0.08 0 0 0.08 0" size="0.065"/>
          <geom class="arm" type="capsule" fromto="0 0 0.03 0 0 0.20" size="0.055"/>

          <!-- E2: theta = q4, d = 0.480, a = 0, alpha = -90 -->
          <body name="link4" pos="0 0 0.48" quat="0.707106781 -0.707106781 0 0">
            <joint name="E2" axis="0 -1 0" pos="0 0.48 0" range="-255 255"
                   armature="0.05" damping="1.13" frictionloss="2.30"/>
            <inertial pos="0 0.1122 0" mass="3.08" fullinertia="0.02827 0.01994 0.01090 0 0 0"/>
            <geom class="arm" type="capsule" fromto="0 0.27 0 0 0.06 0" size="0.045"/>

            <!-- W1: theta = q5, d = 0, a = 0, alpha = +90 -->
            <body name="link5" quat="0.707106781 0.707106781 0 0">
              <joint name="W1" axis="0 1 0" pos="0 0 0" range="-165 165"
                     armature="0.05" damping="1.84" frictionloss="5.51"/>
              <inertial pos="0 0 -0.042" mass="2.07" fullinertia="0.00741 0.00302 0.00699 0 0 0"/>
              <geom class="motor" type="cylinder" fromto="0 -0.05 0 0 0.05 0" size="0.045"/>

              <!-- W2: theta = q6, d = 0.070, a = 0, alpha = 0 -->
              <body name="link6" pos="0 0 0.07">
                <joint name="W2" axis="0 0 1" pos="0 0 -0.07" range="-255 255"
                       armature="0.05" damping="0.81" frictionloss="1.55"/>
                <inertial pos="0 0 -0.048" mass="1.05" fullinertia="0.00135 0.00135 0.00058 0 0 0"/>
                <geom class="arm" type="cylinder" fromto="0 0 -0.045 0 0 0" size="0.04"/>
                <!-- DH frame 6: the paper's end-effector frame EE. -->
                <site name="flange" size="0.005" rgba="1 0 0 1"/>
                <!-- ATI Mini45, SI-290-10: D 45 mm x 15.7 mm, 0.092 kg, on the flange.
                     Its own body, since link6's <inertial> overrides geom masses. -->
                <body name="mini45">
                <geom name="mini45" type="cylinder" fromto="0 0 0 0 0 0.0157" size="0.0225"
                      mass="0.092" rgba="0.55 0.55 0.58 1"/>

                <!-- Everything from here on is seen by the sensor. -->
                <body name="tool_side" pos="0 0 0.0157">
                  <!-- The sensor's measuring frame: its tool-side face, axes of the flange. -->
                  <site name="ft" size="0.004" rgba="0 1 0 1"/>
                  <!-- Handle system (Fig. 1a): a grip around the tool axis and a
                       tool-exchange socket at its end. Our dimensions and mass. -->
                  <body name="handle">
                    <geom name="handle_plate" type="cylinder" fromto="0 0 0 0 0 0.010" size="0.030"
                          mass="0.080" rgba="0.20 0.20 0.22 1"/>
                    <geom name="grip" type="capsule" fromto="0 0 0.030 0 0 0.110" size="0.018"
                          mass="0.220" rgba="0.95 0.55 0.10 1"/>
                    <geom name="socket" type="cylinder" fromto="0 0 0.110 0 0 0.130" size="0.012"
                          mass="0.050" rgba="0.20 0.20 0.22 1"/>
                    <!-- Where the hand holds it. -->
                    <site name="grip" pos="0 0 0.070" size="0.004" rgba="1 1 0 1"/>
                    <include file="tool.xml"/>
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

  <actuator>
    <!-- Joint torque from the velocity servo (sim/velocity_servo.h). Limits are
         the PA10 family's commonly quoted joint torques, see models/README.md. -->
    <motor name="S1" joint="S1" ctrlrange="-232 232"/>
    <motor name="S2" joint="S2" ctrlrange="-232 232"/>
    <motor name="E1" joint="E1" ctrlrange="-100 100"/>
    <motor name="E2" joint="E2" ctrlrange="-14.5 14.5"/>
    <motor name="W1" joint="W1" ctrlrange="-14.5 14.5"/>
    <motor name="W2" joint="W2" ctrlrange="-14.5 14.5"/>
  </actuator>

  <sensor>
    <force name="ft_force" site="ft"/>
    <torque name="ft_torque" site="ft"/>
  </sensor>
</mujoco>
