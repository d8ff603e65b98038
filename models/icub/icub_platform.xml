<!--
  iCub-like infant humanoid, upper body, seated at a table with small toys (paper 000: the
  developing iCub). Written for this repo; no files copied. Public iCub facts used (cited):
    [J] iCub joint names, groups and the version/vergence convention: iCub documentation,
        "iCub Joints" (icub-tech-iit.github.io, icub_kinematics/icub-joints): head joints
        neck_pitch, neck_roll, neck_yaw, eyes_tilt ("common tilt of the eyes"), eyes_version,
        eyes_vergence; arm joints 0-6 shoulder pitch/roll/yaw, elbow, wrist prosup/pitch/yaw and
        7-15 the hand (hand_finger, thumb_oppose, thumb_proximal, thumb_distal, index_proximal,
        index_distal, middle_proximal, middle_distal, pinky).
    [K] Link lengths and joint limits: the iKin kinematic chains of icub-main (iKinFwd.cpp,
        iCubArm and iCubEye): shoulder 0.1433 m above the torso and 0.108 m to the side, upper arm
        0.15228 m, forearm 0.1373 m, hand 0.0625 m; base of the neck 0.1933 m above the torso;
        eyes 0.034 m either side of the midline (baseline 68 mm), 0.054 m ahead of and 0.0825 m
        above the neck. Limits (deg): neck pitch -40..30, roll -70..60, yaw -55..55; eyes tilt
        -35..15, version -50..50, vergence 0..90; shoulder pitch -95.5..5, roll 0..160.8,
        yaw -37..100; elbow 5.5..106; wrist prosup -50..50, pitch -65..10, yaw -25..25.
    [H] Hand motor ranges (deg): hand_finger 0..60, thumb_oppose 10..90, thumb_proximal 0..90,
        index_proximal 0..90, middle_proximal 0..90; thumb_distal, index_distal, middle_distal
        0..180 (one tendon curls two phalanges) and pinky 0..270 (ring and little finger, three
        phalanges each). The iCub hand has 9 motors for 19 joints; tactile sensing on the five
        fingertips (12 taxels each) and the palm (48 taxels) (Schmitz et al., IEEE T-RO 2011).
    [C] Cameras: two eye cameras; the iCub grabbers deliver 320x240 at 30 Hz, and its standard
        calibration at that size has fx = fy ~ 257 px, a vertical field of view of ~50 deg.
  Simplifications (ours): one hinge per motor. A distal motor's hinge is the middle phalanx
  (0..90 = half the motor's 0..180), the distal phalanx rigid with it; pinky is one hinge
  (0..90) carrying the ring and the little finger; hand_finger spreads the index finger only.
  No torso joints (the paper's robot keeps its torso still) and no legs (under the table).

  A template: sim/model_template.h replaces the dollar-brace placeholders; sim/icub_platform.cc
  fills every one (make_icub_platform). Per driven joint J:
    J_home       initial angle, degrees (sim/icub_platform.h, kIcubJoints)
    J_kp         servo gain of J's position actuator; 0 when J is locked
    J_stiffness  joint spring toward J_home, 0; the servo gain when J is locked (holding it at
                 J_home whatever the actuator's ctrl says)
  and upper_arm_length, forearm_length (metres, [K] times arm_link_scale), camera_fovy (deg),
  timestep (s) and contact (enable / disable: collision detection; off only where nothing touches).

  Frames: world z up, floor z = 0; the robot faces +x, its left is +y. The waist (body torso) is
  at (0, 0, 0.6); the table top at z = 0.55, from x = 0.15 to 0.75. Every link frame at zero
  joint angles is parallel to the world frame: arms hang straight down, palms towards the
  midline, thumbs forward; head and eyes look straight ahead (+x).
  Joint conventions (ours, chosen so that the ranges are the iCub's; the Body reports radians):
    neck_pitch   axis -y   positive looks up          neck_roll  axis +x  positive: to its right
    neck_yaw     axis +z   positive looks left        eyes_tilt  axis -y  positive looks up
    eyes_version           positive turns both eyes left (+z)
    eyes_vergence          positive turns the eyes towards each other (0 = parallel)
    shoulder_pitch  axis +y (both)   negative raises the arm forward; -90 = horizontal forward
    shoulder_roll   left +x, right -x   positive raises the arm sideways, away from the body
    shoulder_yaw    left +z, right -z   about the upper arm
    elbow           axis -y (both)   positive flexes the forearm forward
    wrist_prosup    left +z, right -z   about the forearm
    wrist_pitch     left +x, right -x   negative flexes the hand towards the palm
    wrist_yaw       axis +y (both)   positive swings the fingers towards the thumb
    finger flexion (all *_proximal, *_distal, pinky except the thumb): towards the palm
    thumb_oppose    turns the thumb from beside the palm to in front of it
    thumb_proximal, thumb_distal   curl the thumb towards the fingers
    hand_finger     spreads the index finger towards the thumb
  The right side mirrors the left in the xz plane (an axis (ax, ay, az) becomes (-ax, ay, -az)).

  The eyes: [J] exposes version and vergence as joints while each eye has its own pan motor
  (left pan = version + vergence/2 with iCub's signs). MujocoBody drives one MJCF joint per Body
  joint, so the two are real hinges on small motor bodies (eyes_version_motor,
  eyes_vergence_motor) with position servos, and each eye's yaw is two hinges that copy them
  through <equality joint>:
      l_eye_version = eyes_version     l_eye_vergence = -eyes_vergence / 2
      r_eye_version = eyes_version     r_eye_vergence = +eyes_vergence / 2
  so left eye yaw = version - vergence/2 and right eye yaw = version + vergence/2 (yaw positive
  to the left): version moves both eyes the same way, vergence in opposite ways, each about its
  own centre, and the Body presents exactly tilt, version and vergence. The tilt is a real
  common hinge (the iCub's eyes share one tilt motor). The copies are stiff soft constraints
  (solref 0.004); once a move has settled both eyes aim within 0.05 px of the closed form
  (sim/tests/icub_platform_test.cc). The cameras sit at the eye centres (rotation and optical
  centres coincide).

  Servos (position actuators; armature dominates the link inertia, gravity is off as on the NAO
  platform: the servos hold every pose and the toys are mocap bodies):
    arm_joint (neck and arms)  armature 0.05, kp 45, damping 3     omega ~ 25-30 rad/s
    eye_joint                  armature 0.005, kp 18, damping 0.6  omega ~ 55-60 rad/s
    finger_joint               armature 0.001, kp 0.9, damping 0.06
  Collisions: only the hands touch (palms and fingers contype 1), and only the table and the toys
  (conaffinity 1); nothing else collides. Touch sensors: one <touch> per fingertip (sites of
  radius 9.5 mm around the tip, the finger is 6 mm thick) and one per palm face.
  Sites are in group 3 so that the cameras (groups 0-2) do not render them; so are the eyeballs.
  Colours: toy_0 red ball (hue ~0), toy_1 two-coloured cube (yellow hue ~55 / blue hue ~220),
  toy_2 bright white cylinder (emissive: the only thing in view with Value >= 0.95), toy_3 black
  box with two light bands on each side face (strong edges); robot light grey, table and room
  neutral greys (saturation < 0.1). The bands stop 7 mm short of the box's vertical edges, so its
  outline is black against any background: bands round the whole box rendered, on faces turned
  from the light, at the wall's own grey (100 against 103), and the outline vanished there. The
  room has a ceiling: without one the renderer's black showed above the walls, and the black box
  vanished against it. The coloured toys are dark enough (max channel <= 0.78) that lit faces stay
  below Value 0.95, so brightness targets and colour targets are different things.
-->
<mujoco model="icub_platform">
  <compiler angle="degree" inertiafromgeom="auto"/>
  <option timestep="${timestep}" gravity="0 0 0">
    <flag contact="${contact}"/>
  </option>
  <!-- Fixed extent: znear = 0.015 m. -->
  <statistic extent="1.5" center="0.3 0 0.7"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.4 0.4 0.4" specular="0 0 0"/>
    <!-- Speed (issue 5: a stereo vision frame at >= 60 Hz on two cores with software GL): no
         multisampling (offsamples 0 more than doubles the render rate under llvmpipe) and
         coarser spheres and capsules (16 slices, 8 stacks). -->
    <quality shadowsize="0" offsamples="0" numslices="16" numstacks="8"/>
  </visual>

  <asset>
    <material name="robot" rgba="0.72 0.72 0.72 1" specular="0" shininess="0" reflectance="0"/>
    <material name="joint" rgba="0.35 0.35 0.37 1" specular="0" shininess="0" reflectance="0"/>
    <material name="skin" rgba="0.62 0.6 0.58 1" specular="0" shininess="0" reflectance="0"/>
    <material name="floor" rgba="0.4 0.4 0.4 1" specular="0" shininess="0" reflectance="0"/>
    <material name="wall" rgba="0.55 0.55 0.55 1" specular="0" shininess="0" reflectance="0"/>
    <material name="table" rgba="0.42 0.41 0.4 1" specular="0" shininess="0" reflectance="0"/>
    <material name="red" rgba="0.75 0.06 0.06 1" specular="0" shininess="0" reflectance="0"/>
    <material name="yellow" rgba="0.78 0.7 0.08 1" specular="0" shininess="0" reflectance="0"/>
    <material name="blue" rgba="0.08 0.24 0.78 1" specular="0" shininess="0" reflectance="0"/>
    <material name="bright" rgba="1 1 1 1" emission="0.6" specular="0" shininess="0"
              reflectance="0"/>
    <material name="black" rgba="0.05 0.05 0.05 1" specular="0" shininess="0" reflectance="0"/>
    <material name="white" rgba="0.75 0.75 0.75 1" specular="0" shininess="0" reflectance="0"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0" material="robot" density="500"/>
    <site group="3"/>
    <default class="arm_joint">
      <joint type="hinge" limited="true" damping="3" armature="0.05"/>
    </default>
    <default class="eye_joint">
      <joint type="hinge" limited="true" damping="0.6" armature="0.005"/>
    </default>
    <default class="eye_follower">
      <joint type="hinge" limited="false" damping="0" armature="0.001"/>
    </default>
    <default class="finger_joint">
      <joint type="hinge" limited="true" damping="0.06" armature="0.001"/>
    </default>
    <default class="link">
      <geom type="capsule"/>
    </default>
    <default class="hand">
      <geom contype="1" conaffinity="0" material="skin"/>
    </default>
    <default class="finger">
      <geom type="capsule" size="0.006" contype="1" conaffinity="0" material="skin"/>
    </default>
    <default class="toy">
      <geom contype="0" conaffinity="1"/>
    </default>
    <!-- Object files (sim/object_file.h) held by the experimenter: touched by the hand only. -->
    <default class="object">
      <geom contype="0" conaffinity="1" density="500"/>
    </default>
    <default class="servo">
      <position/>
    </default>
  </default>

  <worldbody>
    <light name="overhead" directional="true" pos="0 0 3" dir="0.2 0 -1" diffuse="0.45 0.45 0.45"
           specular="0 0 0" castshadow="false"/>

    <!-- A neutral grey room: floor, four walls 3 m away and a ceiling. -->
    <geom name="floor" type="plane" size="3 3 0.1" material="floor"/>
    <geom name="wall_front" type="box" pos="3 0 1.5" size="0.01 3 1.5" material="wall"/>
    <geom name="wall_back" type="box" pos="-3 0 1.5" size="0.01 3 1.5" material="wall"/>
    <geom name="wall_left" type="box" pos="0 3 1.5" size="3 0.01 1.5" material="wall"/>
    <geom name="wall_right" type="box" pos="0 -3 1.5" size="3 0.01 1.5" material="wall"/>
    <geom name="ceiling" type="box" pos="0 0 3" size="3 3 0.01" material="wall"/>

    <!-- The table: top at z = 0.55 from x = 0.15 to 0.75, 1 m wide; hands and toys touch it. -->
    <geom name="table" type="box" pos="0.45 0 0.53" size="0.3 0.5 0.02" material="table"
          contype="0" conaffinity="1"/>
    <geom name="table_leg" type="box" pos="0.45 0 0.255" size="0.05 0.3 0.255" material="table"/>
    <!-- The seat the robot sits on (its legs are under the table and not modelled). -->
    <geom name="seat" type="box" pos="-0.05 0 0.29" size="0.12 0.14 0.29" material="joint"/>

    <body name="torso" pos="0 0 0.6">
      <geom name="torso_geom" type="box" pos="-0.01 0 0.08" size="0.05 0.085 0.1"/>
      <geom name="chest" type="capsule" fromto="0 -0.09 0.1433 0 0.09 0.1433" size="0.03"/>
      <!-- Head: the neck joints meet at the base of the neck, 0.1933 m above the waist. -->
      <body name="neck_pitch_link" pos="0 0 0.1933" axisangle="0 -1 0 ${neck_pitch_home}">
        <joint name="neck_pitch" class="arm_joint" axis="0 -1 0" range="-40 30"
               ref="${neck_pitch_home}" springref="${neck_pitch_home}"
               stiffness="${neck_pitch_stiffness}"/>
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
        <body name="neck_roll_link" axisangle="1 0 0 ${neck_roll_home}">
          <joint name="neck_roll" class="arm_joint" axis="1 0 0" range="-70 60"
                 ref="${neck_roll_home}" springref="${neck_roll_home}"
                 stiffness="${neck_roll_stiffness}"/>
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
          <body name="neck_yaw_link" axisangle="0 0 1 ${neck_yaw_home}">
            <joint name="neck_yaw" class="arm_joint" axis="0 0 1" range="-55 55"
                   ref="${neck_yaw_home}" springref="${neck_yaw_home}"
                   stiffness="${neck_yaw_stiffness}"/>
            <geom name="neck" class="link" size="0.022" fromto="0 0 0 0 0 0.04" material="joint"/>
            <geom name="head" type="sphere" size="0.058" pos="-0.005 0 0.075" material="robot"/>
            <!-- The eye motors: version and vergence, each a hinge on a massless-looking body whose
                 angle the eye yaw joints copy through <equality> (see the header comment). -->
            <body name="eyes_version_motor" pos="0.054 0 0.0825">
              <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>
              <joint name="eyes_version" class="eye_joint" axis="0 0 1" range="-50 50"
                     springref="0" stiffness="${eyes_version_stiffness}"/>
              <body name="eyes_vergence_motor">
                <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>
                <joint name="eyes_vergence" class="eye_joint" axis="0 0 1" range="0 90"
                       springref="0" stiffness="${eyes_vergence_stiffness}"/>
              </body>
            </body>
            <!-- Eye tilt bar: its hinge runs through both eye centres (0.054 m ahead of the neck
                 axis,
                 0.0825 m above it), so tilt turns each eye about its own centre. -->
            <body name="eyes_tilt_link" pos="0.054 0 0.0825">
              <inertial pos="0 0 0" mass="0.005" diaginertia="1e-6 1e-6 1e-6"/>
              <joint name="eyes_tilt" class="eye_joint" axis="0 -1 0" range="-35 15"
                     springref="0" stiffness="${eyes_tilt_stiffness}"/>
              <body name="l_eye" pos="0 0.034 0">
                <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>
                <joint name="l_eye_version" class="eye_follower" axis="0 0 1"/>
                <body name="l_eye_vergence_link">
                  <joint name="l_eye_vergence" class="eye_follower" axis="0 0 1"/>
                  <geom name="l_eyeball" type="sphere" size="0.012" group="3" material="joint"/>
                  <camera name="left_camera" xyaxes="0 -1 0 0 0 1" fovy="${camera_fovy}"/>
                  <site name="left_eye_centre" size="0.003" group="3"/>
                </body>
              </body>
              <body name="r_eye" pos="0 -0.034 0">
                <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>
                <joint name="r_eye_version" class="eye_follower" axis="0 0 1"/>
                <body name="r_eye_vergence_link">
                  <joint name="r_eye_vergence" class="eye_follower" axis="0 0 1"/>
                  <geom name="r_eyeball" type="sphere" size="0.012" group="3" material="joint"/>
                  <camera name="right_camera" xyaxes="0 -1 0 0 0 1" fovy="${camera_fovy}"/>
                  <site name="right_eye_centre" size="0.003" group="3"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <!-- Left arm: shoulder at (0, 0.108, 0.1433) from the waist. -->
      <body name="l_shoulder_pitch_link" pos="0 0.108 0.1433"
            axisangle="0 1 0 ${l_shoulder_pitch_home}">
        <joint name="l_shoulder_pitch" class="arm_joint" axis="0 1 0" range="-95.5 5"
               ref="${l_shoulder_pitch_home}" springref="${l_shoulder_pitch_home}"
               stiffness="${l_shoulder_pitch_stiffness}"/>
        <geom name="l_shoulder" type="sphere" size="0.03" material="joint"/>
        <site name="l_shoulder" size="0.005" group="3"/>
        <body name="l_shoulder_roll_link" axisangle="1 0 0 ${l_shoulder_roll_home}">
          <joint name="l_shoulder_roll" class="arm_joint" axis="1 0 0" range="0 160.8"
                 ref="${l_shoulder_roll_home}" springref="${l_shoulder_roll_home}"
                 stiffness="${l_shoulder_roll_stiffness}"/>
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
          <body name="l_shoulder_yaw_link" axisangle="0 0 1 ${l_shoulder_yaw_home}">
            <joint name="l_shoulder_yaw" class="arm_joint" axis="0 0 1" range="-37 100"
                   ref="${l_shoulder_yaw_home}" springref="${l_shoulder_yaw_home}"
                   stiffness="${l_shoulder_yaw_stiffness}"/>
            <geom name="l_upper_arm" class="link" size="0.025"
                  fromto="0 0 0 0 0 -${upper_arm_length}"/>
            <body name="l_elbow_link" pos="0 0 -${upper_arm_length}"
                  axisangle="0 -1 0 ${l_elbow_home}">
              <joint name="l_elbow" class="arm_joint" axis="0 -1 0" range="5.5 106"
                     ref="${l_elbow_home}" springref="${l_elbow_home}"
                     stiffness="${l_elbow_stiffness}"/>
              <geom name="l_elbow" type="sphere" size="0.024" material="joint"/>
              <geom name="l_forearm" class="link" size="0.021"
                    fromto="0 0 0 0 0 -${forearm_length}"/>
              <body name="l_wrist_prosup_link" pos="0 0 -${forearm_length}"
                    axisangle="0 0 1 ${l_wrist_prosup_home}">
                <joint name="l_wrist_prosup" class="arm_joint" axis="0 0 1" range="-50 50"
                       ref="${l_wrist_prosup_home}" springref="${l_wrist_prosup_home}"
                       stiffness="${l_wrist_prosup_stiffness}"/>
                <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
                <site name="l_wrist" size="0.005" group="3"/>
                <body name="l_wrist_pitch_link" axisangle="1 0 0 ${l_wrist_pitch_home}">
                  <joint name="l_wrist_pitch" class="arm_joint" axis="1 0 0" range="-65 10"
                         ref="${l_wrist_pitch_home}" springref="${l_wrist_pitch_home}"
                         stiffness="${l_wrist_pitch_stiffness}"/>
                  <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
                  <body name="l_wrist_yaw_link" axisangle="0 1 0 ${l_wrist_yaw_home}">
                    <joint name="l_wrist_yaw" class="arm_joint" axis="0 1 0" range="-25 25"
                           ref="${l_wrist_yaw_home}" springref="${l_wrist_yaw_home}"
                           stiffness="${l_wrist_yaw_stiffness}"/>
                    <!-- Left hand: palm towards the midline (normal -y), thumb forward (+x) at zero
                         angles. -->
                    <geom name="l_palm" class="hand" type="box" pos="0 0 -0.03"
                          size="0.025 0.009 0.03"/>
                    ${l_hand_cover}
                    <site name="left_palm" type="box" pos="0 -0.009 -0.03"
                          size="0.0255 0.004 0.0305"
                          group="3"/>
                    <site name="l_palm_centre" pos="0 -0.009 -0.03" size="0.004" group="3"/>
                    <site name="l_hand_centre" pos="0 0 -0.03" size="0.004" group="3"/>
                    <!-- Where a held object's centre sits: 25 mm out from the palm face. -->
                    <site name="l_grasp_point" pos="0 -0.034 -0.03" size="0.004" group="3"/>
                    <body name="l_thumb_oppose_link" pos="0.026 -0.005 -0.015"
                          axisangle="0 0 -1 ${l_thumb_oppose_home}">
                      <joint name="l_thumb_oppose" class="finger_joint" axis="0 0 -1" range="10 90"
                             ref="${l_thumb_oppose_home}" springref="${l_thumb_oppose_home}"
                             stiffness="${l_thumb_oppose_stiffness}"/>
                      <geom name="l_thumb_base" class="hand" type="sphere" size="0.007"/>
                      <body name="l_thumb_proximal_link" axisangle="0 1 0 ${l_thumb_proximal_home}">
                        <joint name="l_thumb_proximal" class="finger_joint" axis="0 1 0"
                               range="0 90"
                               ref="${l_thumb_proximal_home}" springref="${l_thumb_proximal_home}"
                               stiffness="${l_thumb_proximal_stiffness}"/>
                        <geom name="l_thumb_proximal" class="finger" fromto="0 0 0 0.022 0 0"/>
                        <body name="l_thumb_distal_link" pos="0.022 0 0"
                              axisangle="0 1 0 ${l_thumb_distal_home}">
                          <joint name="l_thumb_distal" class="finger_joint" axis="0 1 0"
                                 range="0 90"
                                 ref="${l_thumb_distal_home}" springref="${l_thumb_distal_home}"
                                 stiffness="${l_thumb_distal_stiffness}"/>
                          <geom name="l_thumb_distal" class="finger" fromto="0 0 0 0.02 0 0"/>
                          <site name="left_thumb_tip" type="sphere" pos="0.02 0 0" size="0.0095"
                                group="3"/>
                        </body>
                      </body>
                    </body>
                    <body name="l_hand_finger_link" pos="0.018 0 -0.06"
                          axisangle="0 -1 0 ${l_hand_finger_home}">
                      <joint name="l_hand_finger" class="finger_joint" axis="0 -1 0" range="0 60"
                             ref="${l_hand_finger_home}" springref="${l_hand_finger_home}"
                             stiffness="${l_hand_finger_stiffness}"/>
                      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
                      <body name="l_index_proximal_link"
                            axisangle="-1 0 0 ${l_index_proximal_home}">
                        <joint name="l_index_proximal" class="finger_joint" axis="-1 0 0"
                               range="0 90"
                               ref="${l_index_proximal_home}" springref="${l_index_proximal_home}"
                               stiffness="${l_index_proximal_stiffness}"/>
                        <geom name="l_index_proximal" class="finger" fromto="0 0 0 0 0 -0.025"/>
                        <body name="l_index_distal_link" pos="0 0 -0.025"
                              axisangle="-1 0 0 ${l_index_distal_home}">
                          <joint name="l_index_distal" class="finger_joint" axis="-1 0 0"
                                 range="0 90"
                                 ref="${l_index_distal_home}" springref="${l_index_distal_home}"
                                 stiffness="${l_index_distal_stiffness}"/>
                          <geom name="l_index_distal" class="finger" fromto="0 0 0 0 0 -0.022"/>
                          <site name="left_index_tip" type="sphere" pos="0 0 -0.022" size="0.0095"
                                group="3"/>
                        </body>
                      </body>
                    </body>
                    <body name="l_middle_proximal_link" pos="0.006 0 -0.06"
                          axisangle="-1 0 0 ${l_middle_proximal_home}">
                      <joint name="l_middle_proximal" class="finger_joint" axis="-1 0 0"
                             range="0 90"
                             ref="${l_middle_proximal_home}" springref="${l_middle_proximal_home}"
                             stiffness="${l_middle_proximal_stiffness}"/>
                      <geom name="l_middle_proximal" class="finger" fromto="0 0 0 0 0 -0.027"/>
                      <body name="l_middle_distal_link" pos="0 0 -0.027"
                            axisangle="-1 0 0 ${l_middle_distal_home}">
                        <joint name="l_middle_distal" class="finger_joint" axis="-1 0 0"
                               range="0 90"
                               ref="${l_middle_distal_home}" springref="${l_middle_distal_home}"
                               stiffness="${l_middle_distal_stiffness}"/>
                        <geom name="l_middle_distal" class="finger" fromto="0 0 0 0 0 -0.024"/>
                        <site name="left_middle_tip" type="sphere" pos="0 0 -0.024" size="0.0095"
                              group="3"/>
                      </body>
                    </body>
                    <body name="l_pinky_link" pos="-0.012 0 -0.06"
                          axisangle="-1 0 0 ${l_pinky_home}">
                      <joint name="l_pinky" class="finger_joint" axis="-1 0 0" range="0 90"
                             ref="${l_pinky_home}" springref="${l_pinky_home}"
                             stiffness="${l_pinky_stiffness}"/>
                      <geom name="l_ring" class="finger" fromto="0.006 0 0 0.006 0 -0.044"/>
                      <geom name="l_little" class="finger" size="0.0055"
                            fromto="-0.006 0 0 -0.006 0 -0.036"/>
                      <site name="left_ring_tip" type="sphere" pos="0.006 0 -0.044" size="0.0095"
                            group="3"/>
                      <site name="left_little_tip" type="sphere" pos="-0.006 0 -0.036" size="0.009"
                            group="3"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <!-- Right arm: shoulder at (0, -0.108, 0.1433) from the waist. -->
      <body name="r_shoulder_pitch_link" pos="0 -0.108 0.1433"
            axisangle="0 1 0 ${r_shoulder_pitch_home}">
        <joint name="r_shoulder_pitch" class="arm_joint" axis="0 1 0" range="-95.5 5"
               ref="${r_shoulder_pitch_home}" springref="${r_shoulder_pitch_home}"
               stiffness="${r_shoulder_pitch_stiffness}"/>
        <geom name="r_shoulder" type="sphere" size="0.03" material="joint"/>
        <site name="r_shoulder" size="0.005" group="3"/>
        <body name="r_shoulder_roll_link" axisangle="-1 0 0 ${r_shoulder_roll_home}">
          <joint name="r_shoulder_roll" class="arm_joint" axis="-1 0 0" range="0 160.8"
                 ref="${r_shoulder_roll_home}" springref="${r_shoulder_roll_home}"
                 stiffness="${r_shoulder_roll_stiffness}"/>
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
          <body name="r_shoulder_yaw_link" axisangle="0 0 -1 ${r_shoulder_yaw_home}">
            <joint name="r_shoulder_yaw" class="arm_joint" axis="0 0 -1" range="-37 100"
                   ref="${r_shoulder_yaw_home}" springref="${r_shoulder_yaw_home}"
                   stiffness="${r_shoulder_yaw_stiffness}"/>
            <geom name="r_upper_arm" class="link" size="0.025"
                  fromto="0 0 0 0 0 -${upper_arm_length}"/>
            <body name="r_elbow_link" pos="0 0 -${upper_arm_length}"
                  axisangle="0 -1 0 ${r_elbow_home}">
              <joint name="r_elbow" class="arm_joint" axis="0 -1 0" range="5.5 106"
                     ref="${r_elbow_home}" springref="${r_elbow_home}"
                     stiffness="${r_elbow_stiffness}"/>
              <geom name="r_elbow" type="sphere" size="0.024" material="joint"/>
              <geom name="r_forearm" class="link" size="0.021"
                    fromto="0 0 0 0 0 -${forearm_length}"/>
              <body name="r_wrist_prosup_link" pos="0 0 -${forearm_length}"
                    axisangle="0 0 -1 ${r_wrist_prosup_home}">
                <joint name="r_wrist_prosup" class="arm_joint" axis="0 0 -1" range="-50 50"
                       ref="${r_wrist_prosup_home}" springref="${r_wrist_prosup_home}"
                       stiffness="${r_wrist_prosup_stiffness}"/>
                <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
                <site name="r_wrist" size="0.005" group="3"/>
                <body name="r_wrist_pitch_link" axisangle="-1 0 0 ${r_wrist_pitch_home}">
                  <joint name="r_wrist_pitch" class="arm_joint" axis="-1 0 0" range="-65 10"
                         ref="${r_wrist_pitch_home}" springref="${r_wrist_pitch_home}"
                         stiffness="${r_wrist_pitch_stiffness}"/>
                  <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
                  <body name="r_wrist_yaw_link" axisangle="0 1 0 ${r_wrist_yaw_home}">
                    <joint name="r_wrist_yaw" class="arm_joint" axis="0 1 0" range="-25 25"
                           ref="${r_wrist_yaw_home}" springref="${r_wrist_yaw_home}"
                           stiffness="${r_wrist_yaw_stiffness}"/>
                    <!-- Right hand: palm towards the midline (normal +y), thumb forward (+x) at
                         zero angles. -->
                    <geom name="r_palm" class="hand" type="box" pos="0 0 -0.03"
                          size="0.025 0.009 0.03"/>
                    ${r_hand_cover}
                    <site name="right_palm" type="box" pos="0 0.009 -0.03"
                          size="0.0255 0.004 0.0305"
                          group="3"/>
                    <site name="r_palm_centre" pos="0 0.009 -0.03" size="0.004" group="3"/>
                    <site name="r_hand_centre" pos="0 0 -0.03" size="0.004" group="3"/>
                    <!-- Where a held object's centre sits: 25 mm out from the palm face. -->
                    <site name="r_grasp_point" pos="0 0.034 -0.03" size="0.004" group="3"/>
                    <body name="r_thumb_oppose_link" pos="0.026 0.005 -0.015"
                          axisangle="0 0 1 ${r_thumb_oppose_home}">
                      <joint name="r_thumb_oppose" class="finger_joint" axis="0 0 1" range="10 90"
                             ref="${r_thumb_oppose_home}" springref="${r_thumb_oppose_home}"
                             stiffness="${r_thumb_oppose_stiffness}"/>
                      <geom name="r_thumb_base" class="hand" type="sphere" size="0.007"/>
                      <body name="r_thumb_proximal_link" axisangle="0 1 0 ${r_thumb_proximal_home}">
                        <joint name="r_thumb_proximal" class="finger_joint" axis="0 1 0"
                               range="0 90"
                               ref="${r_thumb_proximal_home}" springref="${r_thumb_proximal_home}"
                               stiffness="${r_thumb_proximal_stiffness}"/>
                        <geom name="r_thumb_proximal" class="finger" fromto="0 0 0 0.022 0 0"/>
                        <body name="r_thumb_distal_link" pos="0.022 0 0"
                              axisangle="0 1 0 ${r_thumb_distal_home}">
                          <joint name="r_thumb_distal" class="finger_joint" axis="0 1 0"
                                 range="0 90"
                                 ref="${r_thumb_distal_home}" springref="${r_thumb_distal_home}"
                                 stiffness="${r_thumb_distal_stiffness}"/>
                          <geom name="r_thumb_distal" class="finger" fromto="0 0 0 0.02 0 0"/>
                          <site name="right_thumb_tip" type="sphere" pos="0.02 0 0" size="0.0095"
                                group="3"/>
                        </body>
                      </body>
                    </body>
                    <body name="r_hand_finger_link" pos="0.018 0 -0.06"
                          axisangle="0 -1 0 ${r_hand_finger_home}">
                      <joint name="r_hand_finger" class="finger_joint" axis="0 -1 0" range="0 60"
                             ref="${r_hand_finger_home}" springref="${r_hand_finger_home}"
                             stiffness="${r_hand_finger_stiffness}"/>
                      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
                      <body name="r_index_proximal_link" axisangle="1 0 0 ${r_index_proximal_home}">
                        <joint name="r_index_proximal" class="finger_joint" axis="1 0 0"
                               range="0 90"
                               ref="${r_index_proximal_home}" springref="${r_index_proximal_home}"
                               stiffness="${r_index_proximal_stiffness}"/>
                        <geom name="r_index_proximal" class="finger" fromto="0 0 0 0 0 -0.025"/>
                        <body name="r_index_distal_link" pos="0 0 -0.025"
                              axisangle="1 0 0 ${r_index_distal_home}">
                          <joint name="r_index_distal" class="finger_joint" axis="1 0 0"
                                 range="0 90"
                                 ref="${r_index_distal_home}" springref="${r_index_distal_home}"
                                 stiffness="${r_index_distal_stiffness}"/>
                          <geom name="r_index_distal" class="finger" fromto="0 0 0 0 0 -0.022"/>
                          <site name="right_index_tip" type="sphere" pos="0 0 -0.022" size="0.0095"
                                group="3"/>
                        </body>
                      </body>
                    </body>
                    <body name="r_middle_proximal_link" pos="0.006 0 -0.06"
                          axisangle="1 0 0 ${r_middle_proximal_home}">
                      <joint name="r_middle_proximal" class="finger_joint" axis="1 0 0" range="0 90"
                             ref="${r_middle_proximal_home}" springref="${r_middle_proximal_home}"
                             stiffness="${r_middle_proximal_stiffness}"/>
                      <geom name="r_middle_proximal" class="finger" fromto="0 0 0 0 0 -0.027"/>
                      <body name="r_middle_distal_link" pos="0 0 -0.027"
                            axisangle="1 0 0 ${r_middle_distal_home}">
                        <joint name="r_middle_distal" class="finger_joint" axis="1 0 0" range="0 90"
                               ref="${r_middle_distal_home}" springref="${r_middle_distal_home}"
                               stiffness="${r_middle_distal_stiffness}"/>
                        <geom name="r_middle_distal" class="finger" fromto="0 0 0 0 0 -0.024"/>
                        <site name="right_middle_tip" type="sphere" pos="0 0 -0.024" size="0.0095"
                              group="3"/>
                      </body>
                    </body>
                    <body name="r_pinky_link" pos="-0.012 0 -0.06"
                          axisangle="1 0 0 ${r_pinky_home}">
                      <joint name="r_pinky" class="finger_joint" axis="1 0 0" range="0 90"
                             ref="${r_pinky_home}" springref="${r_pinky_home}"
                             stiffness="${r_pinky_stiffness}"/>
                      <geom name="r_ring" class="finger" fromto="0.006 0 0 0.006 0 -0.044"/>
                      <geom name="r_little" class="finger" size="0.0055"
                            fromto="-0.006 0 0 -0.006 0 -0.036"/>
                      <site name="right_ring_tip" type="sphere" pos="0.006 0 -0.044" size="0.0095"
                            group="3"/>
                      <site name="right_little_tip" type="sphere" pos="-0.006 0 -0.036" size="0.009"
                            group="3"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- Object files, as mocap bodies parked behind the robot (IcubPlatformParams::objects). -->
${objects}
    <!-- Toys: mocap bodies the experimenter places and moves (MujocoBody::set_mocap_position).
         Their home positions are on the table in the home view of both eyes. -->
    <body name="toy_0" mocap="true" pos="0.5 0.1 0.575">
      <geom name="toy_0_geom" class="toy" type="sphere" size="0.025" material="red"/>
    </body>
    <body name="toy_1" mocap="true" pos="0.5 -0.1 0.57">
      <geom name="toy_1_geom" class="toy" type="box" pos="0 0 -0.01" size="0.02 0.02 0.01"
            material="yellow"/>
      <geom name="toy_1_top" class="toy" type="box" pos="0 0 0.01" size="0.02 0.02 0.01"
            material="blue"/>
    </body>
    <body name="toy_2" mocap="true" pos="0.6 0.0 0.57">
      <geom name="toy_2_geom" class="toy" type="cylinder" size="0.02 0.02" material="bright"/>
    </body>
    <body name="toy_3" mocap="true" pos="0.42 0.0 0.575">
      <geom name="toy_3_geom" class="toy" type="box" size="0.025 0.025 0.025" material="black"/>
      <geom name="toy_3_band_top_front" class="toy" type="box" pos="0.0255 0 0.01"
            size="0.0006 0.018 0.005" material="white"/>
      <geom name="toy_3_band_top_back" class="toy" type="box" pos="-0.0255 0 0.01"
            size="0.0006 0.018 0.005" material="white"/>
      <geom name="toy_3_band_top_left" class="toy" type="box" pos="0 0.0255 0.01"
            size="0.018 0.0006 0.005" material="white"/>
      <geom name="toy_3_band_top_right" class="toy" type="box" pos="0 -0.0255 0.01"
            size="0.018 0.0006 0.005" material="white"/>
      <geom name="toy_3_band_bottom_front" class="toy" type="box" pos="0.0255 0 -0.01"
            size="0.0006 0.018 0.005" material="white"/>
      <geom name="toy_3_band_bottom_back" class="toy" type="box" pos="-0.0255 0 -0.01"
            size="0.0006 0.018 0.005" material="white"/>
      <geom name="toy_3_band_bottom_left" class="toy" type="box" pos="0 0.0255 -0.01"
            size="0.018 0.0006 0.005" material="white"/>
      <geom name="toy_3_band_bottom_right" class="toy" type="box" pos="0 -0.0255 -0.01"
            size="0.018 0.0006 0.005" material="white"/>
    </body>
  </worldbody>

  <equality>
    <joint name="l_eye_version_copy" joint1="l_eye_version" joint2="eyes_version"
           polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="r_eye_version_copy" joint1="r_eye_version" joint2="eyes_version"
           polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="l_eye_vergence_copy" joint1="l_eye_vergence" joint2="eyes_vergence"
           polycoef="0 -0.5 0 0 0" solref="0.004 1"/>
    <joint name="r_eye_vergence_copy" joint1="r_eye_vergence" joint2="eyes_vergence"
           polycoef="0 0.5 0 0 0" solref="0.004 1"/>
  </equality>

  <actuator>
    <position name="neck_pitch_servo" joint="neck_pitch" kp="${neck_pitch_kp}"/>
    <position name="neck_roll_servo" joint="neck_roll" kp="${neck_roll_kp}"/>
    <position name="neck_yaw_servo" joint="neck_yaw" kp="${neck_yaw_kp}"/>
    <position name="eyes_tilt_servo" joint="eyes_tilt" kp="${eyes_tilt_kp}"/>
    <position name="eyes_version_servo" joint="eyes_version" kp="${eyes_version_kp}"/>
    <position name="eyes_vergence_servo" joint="eyes_vergence" kp="${eyes_vergence_kp}"/>
    <position name="l_shoulder_pitch_servo" joint="l_shoulder_pitch" kp="${l_shoulder_pitch_kp}"/>
    <position name="l_shoulder_roll_servo" joint="l_shoulder_roll" kp="${l_shoulder_roll_kp}"/>
    <position name="l_shoulder_yaw_servo" joint="l_shoulder_yaw" kp="${l_shoulder_yaw_kp}"/>
    <position name="l_elbow_servo" joint="l_elbow" kp="${l_elbow_kp}"/>
    <position name="l_wrist_prosup_servo" joint="l_wrist_prosup" kp="${l_wrist_prosup_kp}"/>
    <position name="l_wrist_pitch_servo" joint="l_wrist_pitch" kp="${l_wrist_pitch_kp}"/>
    <position name="l_wrist_yaw_servo" joint="l_wrist_yaw" kp="${l_wrist_yaw_kp}"/>
    <position name="l_thumb_oppose_servo" joint="l_thumb_oppose" kp="${l_thumb_oppose_kp}"/>
    <position name="l_thumb_proximal_servo" joint="l_thumb_proximal" kp="${l_thumb_proximal_kp}"/>
    <position name="l_thumb_distal_servo" joint="l_thumb_distal" kp="${l_thumb_distal_kp}"/>
    <position name="l_hand_finger_servo" joint="l_hand_finger" kp="${l_hand_finger_kp}"/>
    <position name="l_index_proximal_servo" joint="l_index_proximal" kp="${l_index_proximal_kp}"/>
    <position name="l_index_distal_servo" joint="l_index_distal" kp="${l_index_distal_kp}"/>
    <position name="l_middle_proximal_servo" joint="l_middle_proximal"
              kp="${l_middle_proximal_kp}"/>
    <position name="l_middle_distal_servo" joint="l_middle_distal" kp="${l_middle_distal_kp}"/>
    <position name="l_pinky_servo" joint="l_pinky" kp="${l_pinky_kp}"/>
    <position name="r_shoulder_pitch_servo" joint="r_shoulder_pitch" kp="${r_shoulder_pitch_kp}"/>
    <position name="r_shoulder_roll_servo" joint="r_shoulder_roll" kp="${r_shoulder_roll_kp}"/>
    <position name="r_shoulder_yaw_servo" joint="r_shoulder_yaw" kp="${r_shoulder_yaw_kp}"/>
    <position name="r_elbow_servo" joint="r_elbow" kp="${r_elbow_kp}"/>
    <position name="r_wrist_prosup_servo" joint="r_wrist_prosup" kp="${r_wrist_prosup_kp}"/>
    <position name="r_wrist_pitch_servo" joint="r_wrist_pitch" kp="${r_wrist_pitch_kp}"/>
    <position name="r_wrist_yaw_servo" joint="r_wrist_yaw" kp="${r_wrist_yaw_kp}"/>
    <position name="r_thumb_oppose_servo" joint="r_thumb_oppose" kp="${r_thumb_oppose_kp}"/>
    <position name="r_thumb_proximal_servo" joint="r_thumb_proximal" kp="${r_thumb_proximal_kp}"/>
    <position name="r_thumb_distal_servo" joint="r_thumb_distal" kp="${r_thumb_distal_kp}"/>
    <position name="r_hand_finger_servo" joint="r_hand_finger" kp="${r_hand_finger_kp}"/>
    <position name="r_index_proximal_servo" joint="r_index_proximal" kp="${r_index_proximal_kp}"/>
    <position name="r_index_distal_servo" joint="r_index_distal" kp="${r_index_distal_kp}"/>
    <position name="r_middle_proximal_servo" joint="r_middle_proximal"
              kp="${r_middle_proximal_kp}"/>
    <position name="r_middle_distal_servo" joint="r_middle_distal" kp="${r_middle_distal_kp}"/>
    <position name="r_pinky_servo" joint="r_pinky" kp="${r_pinky_kp}"/>
  </actuator>

  <sensor>
    <touch name="left_thumb_tip" site="left_thumb_tip"/>
    <touch name="left_index_tip" site="left_index_tip"/>
    <touch name="left_middle_tip" site="left_middle_tip"/>
    <touch name="left_ring_tip" site="left_ring_tip"/>
    <touch name="left_little_tip" site="left_little_tip"/>
    <touch name="left_palm" site="left_palm"/>
    <touch name="right_thumb_tip" site="right_thumb_tip"/>
    <touch name="right_index_tip" site="right_index_tip"/>
    <touch name="right_middle_tip" site="right_middle_tip"/>
    <touch name="right_ring_tip" site="right_ring_tip"/>
    <touch name="right_little_tip" site="right_little_tip"/>
    <touch name="right_palm" site="right_palm"/>
  </sensor>
</mujoco>
