<!-- A pointer in the handle's socket for the pivot experiment (Sec. 5.2.2,
     Fig. 9), with the TCP at its tip: a 150 mm steel rod, D 8 mm (0.059 kg),
     on the tool axis. Our dimensions; the paper calibrated its EE T_TCP with
     the navigation system. -->
<mujoco>
  <body name="pointer" pos="0 0 0.130">
    <geom name="pointer_rod" type="cylinder" fromto="0 0 0 0 0 0.150" size="0.004"
          mass="0.059" rgba="0.75 0.75 0.80 1"/>
    <site name="tcp" pos="0 0 0.150" size="0.003" rgba="1 0 1 1"/>
  </body>
</mujoco>
