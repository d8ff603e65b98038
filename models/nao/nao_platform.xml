<!--
  NAO-like sitting humanoid (2-DOF head with the top camera, 5-DOF right arm with a green arm-tip
  marker) and the world of paper 002 Sec. III-A: a cup, an occluder and a blue marker on a stick
  held by a scripted person. Written for this repo from NAO V5 public documentation (link lengths,
  joint ranges, top-camera placement and field of view); no files copied.

  A template: sim/model_template.h replaces the dollar-brace placeholders; sim/nao_platform.cc
  fills every one of them (see make_nao_platform). Per joint J:
    J_home       initial angle, degrees (sim/nao_platform.h, nao_home_deg)
    J_kp         servo gain of J's position actuator, 9 N m/rad; 0 when J is locked
    J_stiffness  joint spring toward J_home, 0; 9 N m/rad when J is locked (the locked joint's
                 servo, holding it at J_home whatever the actuator's ctrl says)
  arm_tip_material: green, or robot (the marker painted over: a feature the robot never sees).
  Arm lengths (NAO V5 values times arm_link_scale, metres): upper_arm_length 0.105,
  elbow_offset_y -0.015, forearm_length 0.05595, hand_length 0.05775, arm_tip_offset 0.03.

  Frames: world z up, floor at z = 0; the robot faces +x, its left is +y (NAO's torso frame,
  translated). Torso origin at (0, 0, 0.26): the NAO sits on a low grey seat, its top camera at
  about z = 0.45. Every link frame at zero joint angles is parallel to the world frame.
  Joint conventions (NAO's own; the Body API reports radians; ranges in degrees):
    HeadYaw        axis +z  -119.5 .. 119.5   positive turns the head to its left (+y)
    HeadPitch      axis +y   -38.5 .. 29.5    positive tilts the head down
    RShoulderPitch axis +y  -119.5 .. 119.5   0 = arm straight forward (+x); positive lowers it
    RShoulderRoll  axis +z     -76 .. 18      positive swings the arm toward the body (+y)
    RElbowYaw      axis +x  -119.5 .. 119.5   about the upper arm; turns the elbow's bending plane
    RElbowRoll     axis +z       2 .. 88.5    positive bends the forearm toward the body; at
                                               RElbowYaw = 90 deg it lifts the forearm up
    RWristYaw      axis +x  -104.5 .. 104.5   about the forearm
  Every joint is in its own body, pre-rotated by J_home with ref = J_home, so that qpos = angle
  in NAO's convention and the model starts (mj_resetData) at the home pose.
  Right arm chain (shoulder frame, at zero angles): shoulder (0, -0.098, 0.100) from the torso;
  elbow + (upper_arm_length, elbow_offset_y, 0); wrist + (forearm_length, 0, 0); arm tip (green
  marker, site arm_tip) + (arm_tip_offset, 0, 0): between the wrist and the fingers.
  Head: HeadYaw at (0, 0, 0.1265) from the torso, HeadPitch at the same point; camera top_camera
  at (0.05871, 0, 0.06364) from it, looking along +x tilted 1.2 deg down, vertical FOV 47.64 deg
  (61 deg horizontal at 4:3). Image right = -y, image up = +z at zero head angles.
  Servos: armature 0.01 dominates the link inertia; kp 9, damping 0.6: critically damped,
  omega ~ 30 rad/s, a 10 deg move settles (0.5 deg band) in ~0.16 s. Gravity is off: there are no
  free bodies, and NAO's servos hold the arm; with gravity the home pose would droop.
  Nothing collides (every contype = conaffinity = 0); the scene is for vision.
  Colours: arm-tip marker green (hue ~120), person marker blue (hue ~226), cup orange-red
  (hue ~18), occluder mid grey, robot near-white, floor and walls neutral grey.
-->
<mujoco model="nao_platform">
  <compiler angle="degree" inertiafromgeom="auto"/>
  <option timestep="0.002" gravity="0 0 0"/>
  <!-- Fixed extent: znear = 0.015 m (the arm tip comes within ~0.1 m of the camera). -->
  <statistic extent="1.5" center="0.3 0 0.35"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.4 0.4 0.4" specular="0 0 0"/>
    <!-- Speed (issue 18): no multisampling. MuJoCo's default 4x offscreen multisampling
         costs about half of each frame under llvmpipe; the detectors threshold colour and
         take blob centroids, which anti-aliased edges barely move (docs/performance.md). -->
    <!-- Spheres and capsules of 16 slices and 8 stacks, as in the iCub model: under llvmpipe a
         frame took 1.75 ms at MuJoCo's 28 x 16, 1.2 ms at these (issue 18). -->
    <quality shadowsize="0" offsamples="0" numslices="16" numstacks="8"/>
  </visual>

  <asset>
    <material name="robot" rgba="0.9 0.9 0.9 1" specular="0" shininess="0" reflectance="0"/>
    <material name="joint" rgba="0.6 0.6 0.62 1" specular="0" shininess="0" reflectance="0"/>
    <material name="floor" rgba="0.55 0.55 0.55 1" specular="0" shininess="0" reflectance="0"/>
    <material name="wall" rgba="0.75 0.75 0.75 1" specular="0" shininess="0" reflectance="0"/>
    <material name="seat" rgba="0.4 0.4 0.4 1" specular="0" shininess="0" reflectance="0"/>
    <material name="occluder" rgba="0.45 0.45 0.45 1" specular="0" shininess="0" reflectance="0"/>
    <material name="stick" rgba="0.85 0.85 0.85 1" specular="0" shininess="0" reflectance="0"/>
    <material name="green" rgba="0.1 0.85 0.1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="blue" rgba="0.1 0.3 0.95 1" specular="0" shininess="0" reflectance="0"/>
    <material name="cup" rgba="0.95 0.35 0.1 1" specular="0" shininess="0" reflectance="0"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0" material="robot"/>
    <default class="servo_joint">
      <joint type="hinge" limited="true" damping="0.6" armature="0.01"/>
    </default>
    <default class="link">
      <geom type="capsule"/>
    </default>
  </default>

  <worldbody>
    <light name="overhead" directional="true" pos="0 0 3" dir="0.2 0 -1" diffuse="0.45 0.45 0.45"
           specular="0 0 0" castshadow="false"/>

    <!-- A neutral grey room: floor and four walls 3 m away. -->
    <!-- The plane's third size is its render grid: 3 m draws it as one square, not the 60 x 60
         of a 0.1 m grid (7200 triangles under llvmpipe). Seeds 1-5 summaries are the same with it;
         in the iCub's room it moved saccades and reaching, so the iCub keeps its grid
         (docs/performance.md). -->
    <geom name="floor" type="plane" size="3 3 3" material="floor"/>
    <geom name="wall_front" type="box" pos="3 0 1.5" size="0.01 3 1.5" material="wall"/>
    <geom name="wall_back" type="box" pos="-3 0 1.5" size="0.01 3 1.5" material="wall"/>
    <geom name="wall_left" type="box" pos="0 3 1.5" size="3 0.01 1.5" material="wall"/>
    <geom name="wall_right" type="box" pos="0 -3 1.5" size="3 0.01 1.5" material="wall"/>

    <!-- Low seat and static legs (thighs forward, shins down to the floor). -->
    <geom name="seat" type="box" pos="-0.03 0 0.0725" size="0.08 0.1 0.0725" material="seat"/>
    <geom name="r_thigh" class="link" size="0.03" fromto="0 -0.05 0.175 0.1 -0.05 0.175"/>
    <geom name="l_thigh" class="link" size="0.03" fromto="0 0.05 0.175 0.1 0.05 0.175"/>
    <geom name="r_shin" class="link" size="0.025" fromto="0.1 -0.05 0.175 0.1 -0.05 0.05"/>
    <geom name="l_shin" class="link" size="0.025" fromto="0.1 0.05 0.175 0.1 0.05 0.05"/>
    <geom name="r_foot" type="box" pos="0.13 -0.05 0.025" size="0.08 0.04 0.025"/>
    <geom name="l_foot" type="box" pos="0.13 0.05 0.025" size="0.08 0.04 0.025"/>

    <body name="torso" pos="0 0 0.26">
      <geom name="torso_geom" type="box" pos="-0.01 0 0.035" size="0.05 0.075 0.09"/>
      <!-- Static left arm hanging at the side. -->
      <geom name="l_arm" class="link" size="0.022" fromto="0 0.098 0.1 0.02 0.11 -0.05"/>

      <!-- Head. -->
      <body name="head_yaw_link" pos="0 0 0.1265" axisangle="0 0 1 ${HeadYaw_home}">
        <inertial pos="0 0 0" mass="0.02" diaginertia="1e-5 1e-5 1e-5"/>
        <joint name="HeadYaw" class="servo_joint" axis="0 0 1" range="-119.5 119.5"
               ref="${HeadYaw_home}" springref="${HeadYaw_home}" stiffness="${HeadYaw_stiffness}"/>
        <geom name="neck" type="cylinder" size="0.02 0.01" pos="0 0 -0.005" material="joint"/>
        <body name="head_pitch_link" axisangle="0 1 0 ${HeadPitch_home}">
          <inertial pos="0 0 0.05" mass="0.05" diaginertia="5e-5 5e-5 5e-5"/>
          <joint name="HeadPitch" class="servo_joint" axis="0 1 0" range="-38.5 29.5"
                 ref="${HeadPitch_home}" springref="${HeadPitch_home}"
                 stiffness="${HeadPitch_stiffness}"/>
          <!-- Head sphere; its front (x = 0.055) stays behind the lens (x = 0.05871). -->
          <geom name="head" type="sphere" size="0.055" pos="0 0 0.06"/>
          <camera name="top_camera" pos="0.05871 0 0.06364"
                  xyaxes="0 -1 0 0.020942419883356957 0 0.99978068277270014" fovy="47.64"/>
          <site name="top_camera_lens" pos="0.05871 0 0.06364" size="0.003" rgba="0 0 0 0"/>
        </body>
      </body>

      <!-- Right arm. -->
      <body name="r_shoulder_pitch_link" pos="0 -0.098 0.1"
            axisangle="0 1 0 ${RShoulderPitch_home}">
        <inertial pos="0 0 0" mass="0.02" diaginertia="1e-5 1e-5 1e-5"/>
        <joint name="RShoulderPitch" class="servo_joint" axis="0 1 0" range="-119.5 119.5"
               ref="${RShoulderPitch_home}" springref="${RShoulderPitch_home}"
               stiffness="${RShoulderPitch_stiffness}"/>
        <geom name="r_shoulder" type="sphere" size="0.028" material="joint"/>
        <site name="r_shoulder" pos="0 0 0" size="0.005"/>
        <body name="r_shoulder_roll_link" axisangle="0 0 1 ${RShoulderRoll_home}">
          <inertial pos="0.05 0 0" mass="0.02" diaginertia="1e-5 1e-5 1e-5"/>
          <joint name="RShoulderRoll" class="servo_joint" axis="0 0 1" range="-76 18"
                 ref="${RShoulderRoll_home}" springref="${RShoulderRoll_home}"
                 stiffness="${RShoulderRoll_stiffness}"/>
          <geom name="r_upper_arm" class="link" size="0.022"
                fromto="0 0 0 ${upper_arm_length} ${elbow_offset_y} 0"/>
          <body name="r_elbow_yaw_link" pos="${upper_arm_length} ${elbow_offset_y} 0"
                axisangle="1 0 0 ${RElbowYaw_home}">
            <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
            <joint name="RElbowYaw" class="servo_joint" axis="1 0 0" range="-119.5 119.5"
                   ref="${RElbowYaw_home}" springref="${RElbowYaw_home}"
                   stiffness="${RElbowYaw_stiffness}"/>
            <geom name="r_elbow" type="sphere" size="0.022" material="joint"/>
            <body name="r_elbow_roll_link" axisangle="0 0 1 ${RElbowRoll_home}">
              <inertial pos="0.03 0 0" mass="0.02" diaginertia="1e-5 1e-5 1e-5"/>
              <joint name="RElbowRoll" class="servo_joint" axis="0 0 1" range="2 88.5"
                     ref="${RElbowRoll_home}" springref="${RElbowRoll_home}"
                     stiffness="${RElbowRoll_stiffness}"/>
              <geom name="r_forearm" class="link" size="0.018"
                    fromto="0 0 0 ${forearm_length} 0 0"/>
              <site name="r_wrist" pos="${forearm_length} 0 0" size="0.005"/>
              <body name="r_wrist_link" pos="${forearm_length} 0 0"
                    axisangle="1 0 0 ${RWristYaw_home}">
                <inertial pos="0.03 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
                <joint name="RWristYaw" class="servo_joint" axis="1 0 0" range="-104.5 104.5"
                       ref="${RWristYaw_home}" springref="${RWristYaw_home}"
                       stiffness="${RWristYaw_stiffness}"/>
                <geom name="r_hand" class="link" size="0.014"
                      fromto="0 0 0 ${hand_length} 0 0"/>
                <geom name="r_fingers" type="box" size="0.012 0.006 0.014"
                      pos="${hand_length} 0 0"/>
                <!-- Green arm-tip marker, visual only, between the wrist and the fingers. -->
                <geom name="arm_tip_marker" type="sphere" size="0.02" pos="${arm_tip_offset} 0 0"
                      material="${arm_tip_material}"/>
                <site name="arm_tip" pos="${arm_tip_offset} 0 0" size="0.005"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- The world of the experiments: mocap bodies the experiment's scripted actors move. -->
    <!-- Orange-red cup (a cylinder 0.07 m across, 0.09 m tall), held in the air. -->
    <body name="cup" mocap="true" pos="0.5 0.02 0.24">
      <geom name="cup_geom" type="cylinder" size="0.035 0.045" material="cup"/>
    </body>
    <!-- Grey occluder board facing the robot (0.04 x 0.10 x 0.12 m): wide enough to hide the cup
         (0.07 m), small enough to leave most of the view free at 0.4 m. -->
    <body name="occluder" mocap="true" pos="0.3 0.12 0.3">
      <geom name="occluder_geom" type="box" size="0.02 0.05 0.06" material="occluder"/>
    </body>
    <!-- Blue marker on the end of a thin stick (a chopstick) pointing away from the robot. -->
    <body name="person_marker" mocap="true" pos="0.22 -0.07 0.4">
      <geom name="person_marker_geom" type="sphere" size="0.02" material="blue"/>
      <geom name="person_marker_stick" type="capsule" size="0.004"
            fromto="0.018 0 0.002 0.3 0 0.06" material="stick"/>
    </body>
  </worldbody>

  <actuator>
    <position name="HeadYaw_servo" joint="HeadYaw" kp="${HeadYaw_kp}"/>
    <position name="HeadPitch_servo" joint="HeadPitch" kp="${HeadPitch_kp}"/>
    <position name="RShoulderPitch_servo" joint="RShoulderPitch" kp="${RShoulderPitch_kp}"/>
    <position name="RShoulderRoll_servo" joint="RShoulderRoll" kp="${RShoulderRoll_kp}"/>
    <position name="RElbowYaw_servo" joint="RElbowYaw" kp="${RElbowYaw_kp}"/>
    <position name="RElbowRoll_servo" joint="RElbowRoll" kp="${RElbowRoll_kp}"/>
    <position name="RWristYaw_servo" joint="RWristYaw" kp="${RWristYaw_kp}"/>
  </actuator>
</mujoco>
