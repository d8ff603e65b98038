<!-- Paper 000's two-coloured toy hammer (hues and sizes are ours), lying on its side: a yellow
     handle along x, radius 4 mm, 0.12 m long, and a blue head, 0.06 x 0.025 x 0.025 m, across
     its +x end. The handle is the graspable part (geom "handle": an experimenter holds it out
     by it). Base at the body origin. -->
<mujoco>
  <worldbody>
    <body name="hammer">
      <geom name="handle" type="cylinder" pos="0 0 0.0125" euler="0 90 0" size="0.004 0.06"
            rgba="0.9 0.8 0.1 1"/>
      <geom name="head" type="box" pos="0.0725 0 0.0125" size="0.0125 0.03 0.0125"
            rgba="0.1 0.25 0.85 1"/>
    </body>
  </worldbody>
</mujoco>
