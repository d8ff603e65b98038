<!-- mug_small: a mug, cylinder body of radius 0.033 m and height 0.085 m, handle on +x from
     capsules (ours). Base centre at the body origin. -->
<mujoco>
  <worldbody>
    <body name="mug_small">
      <geom name="body" type="cylinder" pos="0 0 0.0425" size="0.033 0.0425" rgba="0.9 0.9 0.88 1"/>
      <geom name="handle_top" type="capsule" fromto="0.028 0 0.068 0.065 0 0.068" size="0.007"
            rgba="0.9 0.9 0.88 1"/>
      <geom name="handle_bottom" type="capsule" fromto="0.028 0 0.02125 0.065 0 0.02125"
            size="0.007" rgba="0.9 0.9 0.88 1"/>
      <geom name="handle_side" type="capsule" fromto="0.065 0 0.02125 0.065 0 0.068" size="0.007"
            rgba="0.9 0.9 0.88 1"/>
    </body>
  </worldbody>
</mujoco>
