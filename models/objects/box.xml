<!-- box: a 0.1 x 0.08 x 0.08 m box, no handle (ours). Base centre at the body origin. -->
<mujoco>
  <worldbody>
    <body name="box">
      <geom name="body" type="box" pos="0 0 0.04" size="0.05 0.04 0.04" rgba="0.9 0.9 0.8 1"/>
    </body>
  </worldbody>
</mujoco>
