<!-- The spec's hammer (paper000-rest.md 4.1): models/icub/toys/hammer.xml in the cube's two
     colours, a yellow handle and a blue head, so that sight alone cannot tell the two apart and
     only their shape, size and grasp can (objects.dir=models/icub/toys_shared_colours). The
     paper's toys are "different in shape, softness and colour" (Fig. 6). Lying on its side: the
     handle along x, radius 4 mm, 0.12 m long, the head 0.06 x 0.025 x 0.025 m across its +x end.
     The handle is the graspable part (geom "handle": an experimenter holds it out by it). Base at
     the body origin. -->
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
