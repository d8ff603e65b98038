<!-- Paper 000's two-coloured toy hammer (hues and sizes are ours), lying on its side: a green
     handle along x, radius 4 mm, 0.12 m long, and a red head, 0.06 x 0.025 x 0.025 m, across its
     +x end. The paper's toys are "different in shape, softness and colour" (Fig. 6): this pair of
     colours is no other toy's (the cube is yellow and blue, the ball red). The handle is the
     graspable part (geom "handle": an experimenter holds it out by it). Base at the body origin. -->
<mujoco>
  <worldbody>
    <body name="hammer">
      <geom name="handle" type="cylinder" pos="0 0 0.0125" euler="0 90 0" size="0.004 0.06"
            rgba="0.15 0.7 0.2 1"/>
      <geom name="head" type="box" pos="0.0725 0 0.0125" size="0.0125 0.03 0.0125"
            rgba="0.85 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
