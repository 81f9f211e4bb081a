<!-- The PA10 beside two organs: a sphere (R 30 mm, a tumour's margin) and an
     ellipsoid (semi-axes 40, 25, 15 mm, turned 30 deg about z), both from
     tools/anatomy_meshes.py, drawn and touched by nothing (contype 0). A mesh
     boundary names either geom; the tests hold its distances to the shapes'. -->
<mujoco model="pa10 organs">
  <include file="../pa10.xml"/>
  <asset>
    <mesh name="organ_sphere" file="organ_sphere.stl"/>
    <mesh name="organ_ellipsoid" file="organ_ellipsoid.stl"/>
  </asset>
  <worldbody>
    <geom name="organ_sphere" type="mesh" mesh="organ_sphere" pos="0.550 0.080 0.300" rgba="0.75 0.30 0.30 0.6"/>
    <geom name="organ_ellipsoid" type="mesh" mesh="organ_ellipsoid" pos="0.550 -0.090 0.300" euler="0 0 30"
          rgba="0.60 0.25 0.35 0.6"/>
  </worldbody>
</mujoco>
