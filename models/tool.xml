<!-- The handle's socket left empty: the TCP is the flange, as in Sec. 5.1
     (EE T_TCP is the identity). Included by pa10.xml inside body `handle`,
     whose frame is the sensor's tool-side face, 15.7 mm beyond the flange. -->
<mujoco>
  <site name="tcp" pos="0 0 -0.0157" size="0.003" rgba="1 0 1 1"/>
</mujoco>
