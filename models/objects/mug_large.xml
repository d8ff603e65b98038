<!-- mug_large: a mug, cylinder body of radius 0.047 m and height 0.115 m, handle on +x from
     capsules (ours). Base centre at the body origin. -->
<mujoco>
  <worldbody>
    <body name="mug_large">
      <geom name="body" type="cylinder" pos="0 0 0.0575" size="0.047 0.0575" rgba="0.85 0.88 0.92 1"/>
      <geom name="handle_top" type="capsule" fromto="0.042 0 0.092 0.079 0 0.092" size="0.007"
            rgba="0.85 0.88 0.92 1"/>
      <geom name="handle_bottom" type="capsule" fromto="0.042 0 0.02875 0.079 0 0.02875"
            size="0.007" rgba="0.85 0.88 0.92 1"/>
      <geom name="handle_side" type="capsule" fromto="0.079 0 0.02875 0.079 0 0.092" size="0.007"
            rgba="0.85 0.88 0.92 1"/>
    </body>
  </worldbody>
</mujoco>
