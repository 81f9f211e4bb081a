<!-- A drill in the handle's socket for the anatomy example (scenarios/examples/
     anatomy/): a 150 mm bit, D 4 mm, on the tool axis, TCP at its tip. Our
     dimensions (a 4 mm pedicle drill; the bit does not cut: the bone block is
     drawn, not simulated). It touches nothing: contype 0 as the arm. -->
<mujoco>
  <body name="drill" pos="0 0 0.130">
    <geom name="drill_chuck" type="cylinder" fromto="0 0 0 0 0 0.030" size="0.012" mass="0.150"
          rgba="0.30 0.30 0.33 1"/>
    <geom name="drill_bit" type="cylinder" fromto="0 0 0.030 0 0 0.150" size="0.002" mass="0.012"
          rgba="0.80 0.80 0.85 1"/>
    <site name="tcp" pos="0 0 0.150" size="0.002" rgba="1 0 1 1"/>
  </body>
</mujoco>
