<!-- The PA10 over a block of bone with a canal to protect (scenarios/examples/
     anatomy/drill_guide.yaml). A scene file includes the arm, as MuJoCo's own
     scenes do; the meshes come from tools/anatomy_meshes.py. The block's top is
     at z = 300 mm, 20 mm below the drill's start; the canal runs along x,
     12 mm beside the planned axis (x = 500, y = 0), its surface 6 mm from it.
     Neither touches anything (contype 0): the canal is a forbidden region the
     fixture's mesh boundary reads from this geom, and the bone is drawn, not
     cut. -->
<mujoco model="pa10 spine">
  <include file="../pa10.xml"/>
  <asset>
    <mesh name="bone_block" file="bone_block.stl"/>
    <mesh name="canal" file="canal.stl"/>
  </asset>
  <worldbody>
    <geom name="bone_block" type="mesh" mesh="bone_block" pos="0.500 0 0.280" rgba="0.93 0.88 0.72 0.35"/>
    <geom name="canal" type="mesh" mesh="canal" pos="0.500 -0.012 0.280" euler="0 90 0" rgba="0.85 0.15 0.15 0.7"/>
  </worldbody>
</mujoco>
