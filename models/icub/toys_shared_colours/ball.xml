<!-- Paper 000's red ball (the paper: a "red ball"; its size is ours, see
     docs/experiments/grasping.md): radius 0.025 m. Base (lowest point) at the body origin. -->
<mujoco>
  <worldbody>
    <body name="ball">
      <geom name="body" type="sphere" pos="0 0 0.025" size="0.025" rgba="0.85 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
