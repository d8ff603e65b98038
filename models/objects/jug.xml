<!-- jug: a tall cylinder (radius 0.05 m, 0.18 m high) with a spout and a large handle on +x
     (ours). Base centre at the body origin. -->
<mujoco>
  <worldbody>
    <body name="jug">
      <geom name="body" type="cylinder" pos="0 0 0.09" size="0.05 0.09" rgba="0.9 0.85 0.75 1"/>
      <geom name="spout" type="box" pos="-0.055 0 0.165" size="0.015 0.015 0.012"
            rgba="0.9 0.85 0.75 1"/>
      <geom name="handle_top" type="capsule" fromto="0.045 0 0.15 0.09 0 0.15" size="0.008"
            rgba="0.9 0.85 0.75 1"/>
      <geom name="handle_bottom" type="capsule" fromto="0.045 0 0.05 0.09 0 0.05" size="0.008"
            rgba="0.9 0.85 0.75 1"/>
      <geom name="handle_side" type="capsule" fromto="0.09 0 0.05 0.09 0 0.15" size="0.008"
            rgba="0.9 0.85 0.75 1"/>
    </body>
  </worldbody>
</mujoco>
