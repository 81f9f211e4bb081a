<!-- The PA10 over a block of soft tissue (scenarios/examples/anatomy/
     tissue.yaml): a 100 x 100 x 40 mm box whose top is at z = 300 mm. Its
     contact with the probe's ball (contype/conaffinity 2) is set by the
     scenario's tissue key from a published stiffness (vfsim writes solref and
     solimp at load: sim/README.md, "Tissue"), not here. -->
<mujoco model="pa10 liver">
  <include file="../pa10.xml"/>
  <worldbody>
    <geom name="tissue" type="box" size="0.050 0.050 0.020" pos="0.500 0 0.280" contype="2" conaffinity="2"
          condim="1" rgba="0.55 0.18 0.15 0.9"/>
  </worldbody>
</mujoco>
