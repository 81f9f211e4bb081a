<!-- A ball-tipped probe in the handle's socket for touching tissue (scenarios/
     examples/anatomy/tissue.yaml): a 150 mm rod, D 8 mm, ending in a ball of
     R 10 mm whose centre is the TCP (a palpation probe's). The ball alone makes contact (contype 2,
     conaffinity 2: a tissue geom's class in models/anatomy/), so the contact is
     sphere on tissue and its depth is the ball's. Our dimensions. -->
<mujoco>
  <body name="probe" pos="0 0 0.130">
    <geom name="probe_rod" type="cylinder" fromto="0 0 0 0 0 0.140" size="0.004" mass="0.059"
          rgba="0.75 0.75 0.80 1"/>
    <geom name="probe_tip" type="sphere" pos="0 0 0.150" size="0.010" mass="0.030" contype="2" conaffinity="2"
          condim="1" rgba="0.85 0.85 0.90 1"/>
    <site name="tcp" pos="0 0 0.150" size="0.002" rgba="1 0 1 1"/>
  </body>
</mujoco>
