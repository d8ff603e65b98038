<!-- Paper 000's two-coloured cube (the paper: "two coloured"; hues and size are ours): side
     0.06 m, yellow bottom half, blue top half. Base at the body origin. -->
<mujoco>
  <worldbody>
    <body name="cube">
      <geom name="bottom" type="box" pos="0 0 0.015" size="0.03 0.03 0.015"
            rgba="0.9 0.8 0.1 1"/>
      <geom name="top" type="box" pos="0 0 0.045" size="0.03 0.03 0.015"
            rgba="0.1 0.25 0.85 1"/>
    </body>
  </worldbody>
</mujoco>
