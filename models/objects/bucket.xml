<!-- bucket: a cylinder (radius 0.06 m, 0.12 m high) with an arch handle over the top, from
     side to side along y (ours). Base centre at the body origin. -->
<mujoco>
  <worldbody>
    <body name="bucket">
      <geom name="body" type="cylinder" pos="0 0 0.06" size="0.06 0.06" rgba="0.85 0.85 0.9 1"/>
      <geom name="handle_left" type="capsule" fromto="0 0.062 0.1 0 0.045 0.19" size="0.006"
            rgba="0.85 0.85 0.9 1"/>
      <geom name="handle_top" type="capsule" fromto="0 0.045 0.19 0 -0.045 0.19" size="0.006"
            rgba="0.85 0.85 0.9 1"/>
      <geom name="handle_right" type="capsule" fromto="0 -0.045 0.19 0 -0.062 0.1" size="0.006"
            rgba="0.85 0.85 0.9 1"/>
    </body>
  </worldbody>
</mujoco>
