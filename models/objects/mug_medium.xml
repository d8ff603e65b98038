<!-- mug_medium: a mug, cylinder body of radius 0.04 m and height 0.1 m, handle on +x from
     capsules (ours). Base centre at the body origin. -->
<mujoco>
  <worldbody>
    <body name="mug_medium">
      <geom name="body" type="cylinder" pos="0 0 0.05" size="0.04 0.05" rgba="0.92 0.92 0.92 1"/>
      <geom name="handle_top" type="capsule" fromto="0.035 0 0.08 0.072 0 0.08" size="0.007"
            rgba="0.92 0.92 0.92 1"/>
      <geom name="handle_bottom" type="capsule" fromto="0.035 0 0.025 0.072 0 0.025"
            size="0.007" rgba="0.92 0.92 0.92 1"/>
      <geom name="handle_side" type="capsule" fromto="0.072 0 0.025 0.072 0 0.08" size="0.007"
            rgba="0.92 0.92 0.92 1"/>
    </body>
  </worldbody>
</mujoco>
