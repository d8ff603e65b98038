<!-- ball: a sphere of radius 0.04 m, no handle (ours). Base (lowest point) at the body
     origin. -->
<mujoco>
  <worldbody>
    <body name="ball">
      <geom name="body" type="sphere" pos="0 0 0.04" size="0.04" rgba="0.9 0.9 0.9 1"/>
    </body>
  </worldbody>
</mujoco>
