<!-- pan: a shallow cylinder (radius 0.09 m, 0.04 m high) with a long straight handle on +x
     (ours). Base centre at the body origin. -->
<mujoco>
  <worldbody>
    <body name="pan">
      <geom name="body" type="cylinder" pos="0 0 0.02" size="0.09 0.02" rgba="0.8 0.8 0.82 1"/>
      <geom name="handle" type="capsule" fromto="0.088 0 0.03 0.25 0 0.035" size="0.012"
            rgba="0.8 0.8 0.82 1"/>
    </body>
  </worldbody>
</mujoco>
