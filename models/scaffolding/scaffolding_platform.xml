<!--
  The platform of paper 003 (Ugur et al., "Learning to grasp with parental scaffolding"), written
  for this repo: a 7-DOF arm on a vertical bar like a human right arm, a five-fingered 16-DOF hand
  with a 6-axis force/torque sensor between wrist and hand, a black table and a range camera at
  the top right looking at the table. Paper facts used (Sec. II-A): 7-DOF Motoman arm on a
  vertical bar, 16-DOF Gifu hand (thumb 4 DOF, each finger 3), maximum lengths arm 1.23 m and
  hand 0.23 m, SwissRanger SR-4000 176x144 pixels at 0.23 deg per pixel with 1 cm accuracy, Nitta
  6-axis force/moment sensor between hand and wrist; the heavy cables of the hand (Sec. II-B.2).
  Everything else (link lengths, masses, servo gains) is ours: see below.

  A template: sim/model_template.h replaces the dollar-brace placeholders, and
  sim/scaffolding_platform.cc fills every one: timestep, camera_pos, camera_xyaxes, camera_fovy
  and objects (the <body> elements of the loaded object files, each with a free joint).

  Frames: world z up, floor z = 0. The vertical bar stands at x = -0.1; the shoulder is at
  (0, 0, 1.15), the robot faces +x; the table top is at z = 0.75, from x = 0.25 to 0.95 and
  y = -0.45 to 0.45. Every link frame at zero joint angles is parallel to the world frame: the arm
  hangs straight down, the palm faces forward (+x), the thumb is on the robot's right (-y).

  Joints (the paper's numbering q1..q7; Sec. II-B.2 scans q5, q6, q7 from the paper's initial
  posture q = (90, 0, 0, -90, 0, 0, -80) deg, which here holds the upper arm forward, the forearm
  straight up and the hand up in the air, clear of the table and the bar):
    q1 shoulder_pitch  axis -y  +90 raises the arm forward to horizontal       range -60 .. 180
    q2 shoulder_roll   axis -x  positive raises the arm sideways, to the right range -90 .. 90
    q3 upper_arm_roll  axis +z  about the upper arm                            range -170 .. 170
    q4 elbow           axis +y  negative flexes the forearm (forward/up)       range -150 .. 150
    q5 forearm_roll    axis +z  about the forearm                              range -175 .. 175
    q6 wrist_pitch     axis +y  tilts the hand about the wrist                 range -110 .. 110
    q7 hand_roll       axis -z  about h_z, the middle finger direction          range -190 .. 190
  so that q7's axis is h_z, as the paper's last joint (Sec. II-B.1: its rotation comes straight
  from the moment about h_z). Upper arm 0.35 m, forearm 0.33 m (elbow to the wrist centre), wrist
  centre to the force/torque sensor 0.06 m, sensor to the finger tips 0.21 m: 0.95 m in all.
  Hand (16 joints, every finger axis below is in the hand frame at zero angles):
    fingers index, middle, ring, little (index next to the thumb), each
      F_spread  axis +x (palm normal)  abduction in the palm plane               -15 .. 15
      F_prox    axis -y                flexes the proximal phalanx to the palm     0 .. 95
      F_mid     axis -y                flexes the middle phalanx (the distal      0 .. 100
                                       phalanx is rigid with it)
    thumb
      thumb_opposition axis +z  turns the thumb from the palm plane to in front  0 .. 100
      thumb_abduction  axis +x  (thumb frame) swings the thumb towards the      -20 .. 40
                                fingers in its plane
      thumb_prox       axis -y  (thumb frame) curls the thumb                    0 .. 90
      thumb_distal     axis -y  (thumb frame)                                    0 .. 90
  Sites: wrist_ft (the sensor frame: z = h_z, the finger direction; y = h_y, the palm normal; x =
  h_x = y cross z, the paper's end-effector frame), palm_centre (on the palm face), shoulder,
  elbow, wrist, and per finger F_tip plus F_prox_joint / F_mid_joint (the finger joints, for
  first-touch detection). Sites are in group 3, not rendered.

  Servos (position actuators; gravity is on and the servos hold the arm against it):
    shoulder (q1-q3)  kp 900  damping 50  armature 0.5   sag under the arm's weight < 1.2 deg
    elbow (q4)        kp 500  damping 25  armature 0.3
    wrist (q5, q6)    kp 120  damping 5   armature 0.05
    hand roll (q7)    kp 60   damping 2   armature 0.02
    finger joints     kp 1.2  damping 0.05 armature 0.002, torque limited to 0.5 N m: a closing
                      finger presses with ~5-10 N, enough to hold a 0.3 kg mug by friction.
  Masses: upper arm 2.0 kg, forearm 1.5, wrist 0.4, hand (sensor housing, palm, fingers) 1.05 kg.

  Contacts: only the hand touches (palm and fingers: contype 1, conaffinity 0; condim 6 with
  torsional and rolling friction, friction 1.5, stiffer contacts solref 0.01), the table (contype
  0, conaffinity 1) and objects (contype 1, conaffinity 1: they rest on the table and each other);
  the arm and the bar never collide. Elliptic friction cones with impratio 10 and 4 no-slip
  iterations keep grasped objects from creeping (without them a held mug crept ~7 mm/s in the
  hand; with them < 2.5 mm in the test's 1 s hold).
  The palm is 0.08 m across (fingers at +-0.03 m with 9 mm capsules) and the thumb's base sits at
  its edge: a wider palm touched the table in a side grasp of a 0.1 m mug while the thumb closed
  over the rim, so that the grasp held only within a millimetre or two of one height.
  Colours: table black (the SR-4000's range readings on black are noisy, Sec. II-C), robot light
  grey, floor mid grey; objects choose their own (default white).
-->
<mujoco model="scaffolding_platform">
  <compiler angle="degree" inertiafromgeom="auto"/>
  <option timestep="${timestep}" gravity="0 0 -9.81" cone="elliptic" impratio="10" noslip_iterations="4"/>
  <size nconmax="400" njmax="1500"/>
  <statistic extent="2" center="0.4 0 0.9"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.5 0.5 0.5" specular="0 0 0"/>
    <quality shadowsize="0" offsamples="0" numslices="16" numstacks="8"/>
    <map znear="0.01" zfar="20"/>
  </visual>

  <asset>
    <material name="robot" rgba="0.75 0.75 0.75 1" specular="0" shininess="0" reflectance="0"/>
    <material name="joint" rgba="0.4 0.4 0.42 1" specular="0" shininess="0" reflectance="0"/>
    <material name="hand" rgba="0.82 0.8 0.78 1" specular="0" shininess="0" reflectance="0"/>
    <material name="bar" rgba="0.5 0.5 0.52 1" specular="0" shininess="0" reflectance="0"/>
    <material name="floor" rgba="0.45 0.45 0.45 1" specular="0" shininess="0" reflectance="0"/>
    <material name="table" rgba="0.03 0.03 0.03 1" specular="0" shininess="0" reflectance="0"/>
    <material name="object" rgba="0.9 0.9 0.9 1" specular="0" shininess="0" reflectance="0"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0" material="robot"/>
    <site group="3" size="0.005"/>
    <default class="shoulder">
      <joint type="hinge" limited="true" damping="50" armature="0.5"/>
      <position kp="900"/>
    </default>
    <default class="elbow">
      <joint type="hinge" limited="true" damping="25" armature="0.3"/>
      <position kp="500"/>
    </default>
    <default class="wrist">
      <joint type="hinge" limited="true" damping="5" armature="0.05"/>
      <position kp="120"/>
    </default>
    <default class="roll">
      <joint type="hinge" limited="true" damping="2" armature="0.02"/>
      <position kp="60"/>
    </default>
    <default class="finger">
      <joint type="hinge" limited="true" damping="0.05" armature="0.002"/>
      <geom type="capsule" size="0.009" contype="1" conaffinity="0" condim="6"
            friction="1.5 0.02 0.002" material="hand" mass="0.03" solref="0.01 1"
            solimp="0.9 0.95 0.002"/>
      <position kp="1.2" forcelimited="true" forcerange="-0.5 0.5"/>
    </default>
    <default class="palm">
      <geom type="box" contype="1" conaffinity="0" condim="6" friction="1.5 0.02 0.002"
            solref="0.01 1" material="hand"/>
    </default>
    <default class="object">
      <geom contype="1" conaffinity="1" condim="4" friction="1 0.01 0.001" material="object"
            density="500"/>
    </default>
  </default>

  <worldbody>
    <light name="top" directional="true" pos="0.5 0 3" dir="0 0 -1" diffuse="0.5 0.5 0.5"
           specular="0 0 0" castshadow="false"/>
    <!-- The plane's third size is its render grid: 3 m draws it as one square, not the 60 x 60
         of a 0.1 m grid (7200 triangles under llvmpipe). Seeds 1-5 summaries are the same with it;
         in the iCub's room it moved saccades and reaching, so the iCub keeps its grid
         (docs/performance.md). -->
    <geom name="floor" type="plane" size="3 3 3" material="floor" conaffinity="1"/>
    <geom name="table" type="box" pos="0.6 0 0.725" size="0.35 0.45 0.025" material="table"
          contype="0" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>
    <geom name="table_leg" type="box" pos="0.6 0 0.35" size="0.3 0.4 0.35" material="table"/>
    <geom name="bar" type="cylinder" pos="-0.1 0 0.7" size="0.04 0.7" material="bar"/>
    <geom name="mount" type="box" pos="-0.05 0 1.15" size="0.05 0.04 0.05" material="bar"/>
    <camera name="range_camera" mode="fixed" pos="${camera_pos}" xyaxes="${camera_xyaxes}"
            fovy="${camera_fovy}"/>

    <body name="shoulder_link" pos="0 0 1.15">
      <joint name="shoulder_pitch" class="shoulder" axis="0 -1 0" range="-60 180"/>
      <geom type="sphere" size="0.06" material="joint" mass="0.5"/>
      <site name="shoulder"/>
      <body name="shoulder_roll_link">
        <joint name="shoulder_roll" class="shoulder" axis="-1 0 0" range="-90 90"/>
        <geom type="sphere" size="0.055" material="joint" mass="0.3"/>
        <body name="upper_arm">
          <joint name="upper_arm_roll" class="shoulder" axis="0 0 1" range="-170 170"/>
          <geom type="capsule" fromto="0 0 -0.05 0 0 -0.3" size="0.045" mass="2.0"/>
          <body name="elbow_link" pos="0 0 -0.35">
            <joint name="elbow" class="elbow" axis="0 1 0" range="-150 150"/>
            <geom type="sphere" size="0.05" material="joint" mass="0.3"/>
            <site name="elbow"/>
            <body name="forearm">
              <joint name="forearm_roll" class="wrist" axis="0 0 1" range="-175 175"/>
              <geom type="capsule" fromto="0 0 -0.05 0 0 -0.29" size="0.038" mass="1.2"/>
              <body name="wrist_link" pos="0 0 -0.33">
                <joint name="wrist_pitch" class="wrist" axis="0 1 0" range="-110 110"/>
                <geom type="sphere" size="0.038" material="joint" mass="0.2"/>
                <site name="wrist"/>
                <body name="flange">
                  <joint name="hand_roll" class="roll" axis="0 0 -1" range="-190 190"/>
                  <geom type="cylinder" fromto="0 0 -0.02 0 0 -0.05" size="0.035" mass="0.2"/>
                  <!-- The hand: everything below the force/torque sensor. -->
                  <body name="hand" pos="0 0 -0.06">
                    <site name="wrist_ft" xyaxes="0 1 0 1 0 0"/>
                    <geom name="ft_housing" type="cylinder" fromto="0 0 0.01 0 0 -0.01"
                          size="0.04" material="joint" mass="0.15"/>
                    <geom name="palm" class="palm" pos="0 0 -0.065" size="0.016 0.04 0.055"
                          mass="0.5"/>
                    <site name="palm_centre" pos="0.016 0 -0.075"/>
                    <body name="index_base" pos="0 -0.03 -0.12">
                      <joint name="index_spread" class="finger" axis="1 0 0" range="-15 15"/>
                      <joint name="index_prox" class="finger" axis="0 -1 0" range="0 95"/>
                      <site name="index_prox_joint"/>
                      <geom name="index_prox" class="finger" fromto="0 0 0 0 0 -0.045"/>
                      <body name="index_mid_link" pos="0 0 -0.045">
                        <joint name="index_mid" class="finger" axis="0 -1 0" range="0 100"/>
                        <site name="index_mid_joint"/>
                        <geom name="index_dist" class="finger" fromto="0 0 0 0 0 -0.045"/>
                        <site name="index_tip" pos="0 0 -0.054"/>
                      </body>
                    </body>
                    <body name="middle_base" pos="0 -0.01 -0.12">
                      <joint name="middle_spread" class="finger" axis="1 0 0" range="-15 15"/>
                      <joint name="middle_prox" class="finger" axis="0 -1 0" range="0 95"/>
                      <site name="middle_prox_joint"/>
                      <geom name="middle_prox" class="finger" fromto="0 0 0 0 0 -0.05"/>
                      <body name="middle_mid_link" pos="0 0 -0.05">
                        <joint name="middle_mid" class="finger" axis="0 -1 0" range="0 100"/>
                        <site name="middle_mid_joint"/>
                        <geom name="middle_dist" class="finger" fromto="0 0 0 0 0 -0.05"/>
                        <site name="middle_tip" pos="0 0 -0.059"/>
                      </body>
                    </body>
                    <body name="ring_base" pos="0 0.01 -0.12">
                      <joint name="ring_spread" class="finger" axis="1 0 0" range="-15 15"/>
                      <joint name="ring_prox" class="finger" axis="0 -1 0" range="0 95"/>
                      <site name="ring_prox_joint"/>
                      <geom name="ring_prox" class="finger" fromto="0 0 0 0 0 -0.045"/>
                      <body name="ring_mid_link" pos="0 0 -0.045">
                        <joint name="ring_mid" class="finger" axis="0 -1 0" range="0 100"/>
                        <site name="ring_mid_joint"/>
                        <geom name="ring_dist" class="finger" fromto="0 0 0 0 0 -0.045"/>
                        <site name="ring_tip" pos="0 0 -0.054"/>
                      </body>
                    </body>
                    <body name="little_base" pos="0 0.03 -0.12">
                      <joint name="little_spread" class="finger" axis="1 0 0" range="-15 15"/>
                      <joint name="little_prox" class="finger" axis="0 -1 0" range="0 95"/>
                      <site name="little_prox_joint"/>
                      <geom name="little_prox" class="finger" fromto="0 0 0 0 0 -0.04"/>
                      <body name="little_mid_link" pos="0 0 -0.04">
                        <joint name="little_mid" class="finger" axis="0 -1 0" range="0 100"/>
                        <site name="little_mid_joint"/>
                        <geom name="little_dist" class="finger" fromto="0 0 0 0 0 -0.04"/>
                        <site name="little_tip" pos="0 0 -0.049"/>
                      </body>
                    </body>
                    <!-- Thumb: base beside the palm near the wrist, on the robot's right. -->
                    <body name="thumb_base" pos="0.005 -0.04 -0.04">
                      <joint name="thumb_opposition" class="finger" axis="0 0 1" range="0 100"/>
                      <geom name="thumb_meta" class="finger" fromto="0 0 0 0 -0.021 -0.021"/>
                      <body name="thumb_prox_link" pos="0 -0.021 -0.021" euler="-45 0 0">
                        <joint name="thumb_abduction" class="finger" axis="1 0 0"
                               range="-20 40"/>
                        <joint name="thumb_prox" class="finger" axis="0 -1 0" range="0 90"/>
                        <site name="thumb_prox_joint"/>
                        <geom name="thumb_prox" class="finger" fromto="0 0 0 0 0 -0.04"/>
                        <body name="thumb_dist_link" pos="0 0 -0.04">
                          <joint name="thumb_distal" class="finger" axis="0 -1 0" range="0 90"/>
                          <site name="thumb_mid_joint"/>
                          <geom name="thumb_dist" class="finger" fromto="0 0 0 0 0 -0.035"/>
                          <site name="thumb_tip" pos="0 0 -0.044"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
${objects}
  </worldbody>

  <actuator>
    <position name="shoulder_pitch" joint="shoulder_pitch" class="shoulder"/>
    <position name="shoulder_roll" joint="shoulder_roll" class="shoulder"/>
    <position name="upper_arm_roll" joint="upper_arm_roll" class="shoulder"/>
    <position name="elbow" joint="elbow" class="elbow"/>
    <position name="forearm_roll" joint="forearm_roll" class="wrist"/>
    <position name="wrist_pitch" joint="wrist_pitch" class="wrist"/>
    <position name="hand_roll" joint="hand_roll" class="roll"/>
    <position name="thumb_opposition" joint="thumb_opposition" class="finger"/>
    <position name="thumb_abduction" joint="thumb_abduction" class="finger"/>
    <position name="thumb_prox" joint="thumb_prox" class="finger"/>
    <position name="thumb_distal" joint="thumb_distal" class="finger"/>
    <position name="index_spread" joint="index_spread" class="finger"/>
    <position name="index_prox" joint="index_prox" class="finger"/>
    <position name="index_mid" joint="index_mid" class="finger"/>
    <position name="middle_spread" joint="middle_spread" class="finger"/>
    <position name="middle_prox" joint="middle_prox" class="finger"/>
    <position name="middle_mid" joint="middle_mid" class="finger"/>
    <position name="ring_spread" joint="ring_spread" class="finger"/>
    <position name="ring_prox" joint="ring_prox" class="finger"/>
    <position name="ring_mid" joint="ring_mid" class="finger"/>
    <position name="little_spread" joint="little_spread" class="finger"/>
    <position name="little_prox" joint="little_prox" class="finger"/>
    <position name="little_mid" joint="little_mid" class="finger"/>
  </actuator>

  <sensor>
    <force name="wrist_ft_force" site="wrist_ft"/>
    <torque name="wrist_ft_torque" site="wrist_ft"/>
  </sensor>
</mujoco>
