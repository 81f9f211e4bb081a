<mujoco model='no_arm'>
  <worldbody>
    <geom type='sphere' size='0.1'/>
  </worldbody>
</mujoco>
