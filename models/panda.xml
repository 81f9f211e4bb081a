<!--
  Franka Emika Panda (7 joints) with the same ATI Mini45 wrist F/T sensor and
  hands-on handle as pa10.xml: vfsim's second arm, for arms of another joint
  count and for redundancy. Sources and choices: models/README.md, "panda.xml".

  Every link body's frame IS Franka's (Craig's modified-DH) frame i, so the
  published centres of mass and inertias (given in frame i) go in unchanged:
  body i sits at Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i) in its parent and turns
  about its own z. The `flange` site is Franka's flange frame, d = 0.107 m
  beyond frame 7, with no rotation (the Franka Hand's -45 deg mounting about z
  is not part of this model). The geometry is capsules and cylinders of
  roughly the links' size, for pictures only (no mass, no contact).
-->
<mujoco model="panda">
  <compiler angle="radian" autolimits="true"/>
  <!-- 1538 Hz, as pa10.xml: vfsim's loop (the Panda's own FCI runs at 1 kHz). -->
  <option timestep="0.000650195058517555" integrator="Euler" gravity="0 0 -9.81"/>
  <size njmax="64" nconmax="8" nstack="65536"/>

  <default>
    <joint type="hinge" limited="true" axis="0 0 1" armature="0.1"/>
    <geom contype="0" conaffinity="0" density="0"/>
    <default class="arm">
      <geom rgba="0.93 0.93 0.93 1"/>
    </default>
    <default class="joint">
      <geom rgba="0.25 0.25 0.25 1"/>
    </default>
  </default>

  <custom>
    <!-- Joint speed limits joint1..joint7 (rad/s): Franka's datasheet (FCI
         "Robot and interface specifications"). -->
    <numeric name="joint_speed_limit" data="2.1750 2.1750 2.1750 2.1750 2.6100 2.6100 2.6100"/>
  </custom>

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
    <!-- The floor is drawn as a grid of its third size: 10 cm (1 cm took 40 % of a frame). -->
    <geom name="floor" type="plane" size="3 3 0.1" material="floor"/>
    <geom name="mat" type="box" pos="0.3 0 0.001" size="0.8 0.8 0.001" material="mat"/>
    <geom name="wall_back" type="box" pos="-1.5 0 1.25" size="0.02 3 1.25" material="wall"/>
    <geom name="wall_left" type="box" pos="0 1.8 1.25" size="3 0.02 1.25" material="wall"/>
    <camera name="overview" pos="1.500 -1.300 1.000" xyaxes="0.6549 0.7557 0 -0.2636 0.2284 0.9372"/>

    <!-- Link 0, the fixed base: the world origin is Franka's frame 0. -->
    <geom name="base" class="arm" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.09"/>

    <!-- joint1: a = 0, d = 0.333, alpha = 0 -->
    <body name="link1" pos="0 0 0.333">
      <joint name="joint1" range="-2.8973 2.8973" frictionloss="0.2731"/>
      <inertial mass="4.970684" pos="0.003875 0.002081 -0.04762"
                fullinertia="0.70337 0.70661 0.0091170 -0.00013900 0.0067720 0.019169"/>
      <geom class="arm" type="capsule" fromto="0 0 -0.19 0 0 -0.06" size="0.06"/>
      <geom class="joint" type="cylinder" fromto="0 0 -0.06 0 0 0.06" size="0.06"/>

      <!-- joint2: a = 0, d = 0, alpha = -pi/2 -->
      <body name="link2" quat="0.707106781 -0.707106781 0 0">
        <joint name="joint2" range="-1.7628 1.7628" frictionloss="0.4361"/>
        <inertial mass="0.646926" pos="-0.003141 -0.02872 0.003495"
                  fullinertia="0.0079620 2.8110e-2 2.5995e-2 -3.925e-3 1.0254e-2 7.04e-4"/>
        <geom class="joint" type="cylinder" fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
        <geom class="arm" type="capsule" fromto="0 -0.06 0 0 -0.20 0" size="0.06"/>

        <!-- joint3: a = 0, d = 0.316, alpha = +pi/2 -->
        <body name="link3" pos="0 -0.316 0" quat="0.707106781 0.707106781 0 0">
          <joint name="joint3" range="-2.8973 2.8973" frictionloss="0.3203"/>
          <inertial mass="3.228604" pos="2.7518e-2 3.9252e-2 -6.6502e-2"
                    fullinertia="3.7242e-2 3.6155e-2 1.083e-2 -4.761e-3 -1.1396e-2 -1.2805e-2"/>
          <geom class="arm" type="capsule" fromto="0 0 -0.11 0 0 -0.03" size="0.055"/>
          <geom class="arm" type="capsule" fromto="0 0 -0.03 0.0825 0 -0.03" size="0.055"/>

          <!-- joint4: a = 0.0825, d = 0, alpha = +pi/2 -->
          <body name="link4" pos="0.0825 0 0" quat="0.707106781 0.707106781 0 0">
            <joint name="joint4" range="-3.0718 -0.0698" frictionloss="0.6397"/>
            <inertial mass="3.587895" pos="-5.317e-2 1.04419e-1 2.7454e-2"
                      fullinertia="2.5853e-2 1.9552e-2 2.8323e-2 7.796e-3 -1.332e-3 8.641e-3"/>
            <geom class="joint" type="cylinder" fromto="0 0 -0.055 0 0 0.055" size="0.055"/>
            <geom class="arm" type="capsule" fromto="0 0 0.03 -0.0825 0.10 0.03" size="0.05"/>
            <geom class="arm" type="capsule" fromto="-0.0825 0.10 0.03 -0.0825 0.25 0.03" size="0.05"/>

            <!-- joint5: a = -0.0825, d = 0.384, alpha = -pi/2 -->
            <body name="link5" pos="-0.0825 0.384 0" quat="0.707106781 -0.707106781 0 0">
              <joint name="joint5" range="-2.8973 2.8973" frictionloss="0.4195"/>
              <inertial mass="1.225946" pos="-1.1953e-2 4.1065e-2 -3.8437e-2"
                        fullinertia="3.5549e-2 2.9474e-2 8.627e-3 -2.117e-3 -4.037e-3 2.29e-4"/>
              <geom class="arm" type="capsule" fromto="0 0 -0.13 0 0 -0.03" size="0.045"/>
              <geom class="joint" type="cylinder" fromto="0 0 -0.03 0 0 0.03" size="0.05"/>

              <!-- joint6: a = 0, d = 0, alpha = +pi/2 -->
              <body name="link6" quat="0.707106781 0.707106781 0 0">
                <joint name="joint6" range="-0.0175 3.7525" frictionloss="0.1515"/>
                <inertial mass="1.666555" pos="6.0149e-2 -1.4117e-2 -1.0517e-2"
                          fullinertia="1.964e-3 4.354e-3 5.433e-3 1.09e-4 -1.158e-3 3.41e-4"/>
                <geom class="joint" type="cylinder" fromto="0 0 -0.05 0 0 0.05" size="0.05"/>
                <geom class="arm" type="capsule" fromto="0 0 0 0.088 0 0" size="0.045"/>

                <!-- joint7: a = 0.088, d = 0, alpha = +pi/2 -->
                <body name="link7" pos="0.088 0 0" quat="0.707106781 0.707106781 0 0">
                  <joint name="joint7" range="-2.8973 2.8973" frictionloss="0.2824"/>
                  <inertial mass="7.35522e-01" pos="1.0517e-2 -4.252e-3 6.1597e-2"
                            fullinertia="1.2516e-2 1.0027e-2 4.815e-3 -4.28e-4 -1.196e-3 -7.41e-4"/>
                  <geom class="joint" type="cylinder" fromto="0 0 -0.04 0 0 0.09" size="0.045"/>
                  <geom class="arm" type="cylinder" fromto="0 0 0.09 0 0 0.107" size="0.04"/>
                  <!-- Franka's flange frame: Eq. (9)'s EE frame. -->
                  <site name="flange" pos="0 0 0.107" size="0.005" rgba="1 0 0 1"/>
                  <!-- ATI Mini45, SI-290-10, as on pa10.xml. -->
                  <body name="mini45" pos="0 0 0.107">
                  <geom name="mini45" type="cylinder" fromto="0 0 0 0 0 0.0157" size="0.0225"
                        mass="0.092" rgba="0.55 0.55 0.58 1"/>
                  <body name="tool_side" pos="0 0 0.0157">
                    <site name="ft" size="0.004" rgba="0 1 0 1"/>
                    <!-- The handle of pa10.xml, unchanged. -->
                    <body name="handle">
                      <geom name="handle_plate" type="cylinder" fromto="0 0 0 0 0 0.010" size="0.030"
                            mass="0.080" rgba="0.20 0.20 0.22 1"/>
                      <geom name="grip" type="capsule" fromto="0 0 0.030 0 0 0.110" size="0.018"
                            mass="0.220" rgba="0.95 0.55 0.10 1"/>
                      <geom name="socket" type="cylinder" fromto="0 0 0.110 0 0 0.130" size="0.012"
                            mass="0.050" rgba="0.20 0.20 0.22 1"/>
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
    </body>
  </worldbody>

  <actuator>
    <!-- Joint torque from the velocity servo. Limits: Franka's datasheet. -->
    <motor name="actuator1" joint="joint1" ctrlrange="-87 87"/>
    <motor name="actuator2" joint="joint2" ctrlrange="-87 87"/>
    <motor name="actuator3" joint="joint3" ctrlrange="-87 87"/>
    <motor name="actuator4" joint="joint4" ctrlrange="-87 87"/>
    <motor name="actuator5" joint="joint5" ctrlrange="-12 12"/>
    <motor name="actuator6" joint="joint6" ctrlrange="-12 12"/>
    <motor name="actuator7" joint="joint7" ctrlrange="-12 12"/>
  </actuator>

  <sensor>
    <force name="ft_force" site="ft"/>
    <torque name="ft_torque" site="ft"/>
  </sensor>
</mujoco>
