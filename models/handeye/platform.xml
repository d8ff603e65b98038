<!--
  Hand-eye platform: two planar 2-DOF arms on a backplane and a pan/tilt camera looking down on a
  white table (Ontogeny's reconstruction of the paper's set-up; written for this repo).

  A template: sim/model_template.h replaces the dollar-brace placeholders. The experiment's defaults
  (sim/handeye_platform.h, HandEyePlatformParams) are
    upper_arm_length 0.25 m, forearm_length 0.25 m, shoulder_x 0.25 m (= arm_separation 0.5 / 2),
    camera_height 1.3 m, camera_y 0.2 m, camera_fovy 50 deg, object_radius 0.025 m,
    eye_pan_range_deg 35, eye_tilt_range_deg 20 (eye_*_range_rad: the same in radians).

  Frames: world z up, table top at z = 0, backplane front face at y = -0.05, workspace y > 0.
  Joint conventions (the Body API reports radians):
    left_shoulder, left_elbow   axis -z   right_shoulder, right_elbow   axis +z
    so for BOTH arms a positive angle turns the link toward the midline (x = 0).
    shoulder range -75..75 deg, elbow 0..135 deg (0 = straight; positive = bent inward).
    Zero angles: the arm points straight forward (+y).
    Fingertip (left, m = +1; right, m = -1):
      p = shoulder + (m (L1 sin q1 + L2 sin(q1 + q2)), L1 cos q1 + L2 cos(q1 + q2)).
    eye_pan  axis -y: positive pan moves the gaze toward +x (image right).
    eye_tilt axis +x: positive tilt moves the gaze toward +y (image up, away from the backplane).
    At pan = tilt = 0 the camera `eye` looks straight down; image right = world +x, image up = +y.
  Collision bits: table 1; probes and objects 2 (probes touch objects only); everything else 0.
-->
<mujoco model="handeye_platform">
  <compiler angle="degree"/>
  <option timestep="0.002" gravity="0 0 -9.81"/>
  <!-- Fixed extent so znear/zfar and the headlight do not depend on where objects are parked. -->
  <statistic extent="1.5" center="0 0.2 0.3"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.4 0.4 0.4" specular="0 0 0"/>
    <!-- Speed (issue 18): no multisampling. MuJoCo's default 4x offscreen multisampling
         costs about half of each frame under llvmpipe; the detectors threshold colour and
         take blob centroids, which anti-aliased edges barely move (docs/performance.md). -->
    <quality shadowsize="0" offsamples="0"/>
  </visual>

  <asset>
    <material name="white" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="grey" rgba="0.5 0.5 0.5 1" specular="0.1" shininess="0.1" reflectance="0"/>
    <material name="dark" rgba="0.2 0.2 0.2 1" specular="0" shininess="0" reflectance="0"/>
    <material name="green" rgba="0.1 0.85 0.1 1" specular="0" shininess="0" reflectance="0"/>
  </asset>

  <default>
    <!-- Arm links are visual bodies: they collide with nothing (contype = conaffinity = 0). -->
    <default class="link">
      <geom type="capsule" size="0.012" material="grey" contype="0" conaffinity="0" density="1000"/>
    </default>
    <!-- Armature dominates the link inertia so the servo response hardly depends on morphology:
         kp 7 N m/rad, damping 1.6 N m s/rad, armature 0.05 kg m^2 gives a 90 deg move that
         settles in ~0.6 s with at most ~1 deg overshoot. -->
    <default class="arm_joint">
      <joint type="hinge" limited="true" damping="1.6" armature="0.05"/>
    </default>
    <default class="arm_servo">
      <position kp="7" ctrllimited="true"/>
    </default>
    <!-- Eye: armature 0.01, kp 23, damping 0.96 -> critically damped, omega ~ 48 rad/s, a 10 deg
         saccade settles in ~0.12 s. -->
    <default class="eye_joint">
      <joint type="hinge" limited="true" damping="0.96" armature="0.01"/>
    </default>
    <default class="eye_servo">
      <position kp="23" ctrllimited="true"/>
    </default>
    <default class="marker">
      <geom type="sphere" size="0.018" material="green" contype="0" conaffinity="0" density="100"/>
    </default>
    <default class="probe">
      <geom type="sphere" size="0.012" material="dark" contype="2" conaffinity="2" density="100"/>
    </default>
    <default class="object">
      <geom type="cylinder" size="${object_radius} 0.03" material="green" contype="2" conaffinity="2"/>
    </default>
  </default>

  <worldbody>
    <light name="overhead" directional="true" pos="0 0.2 3" dir="0 0 -1" diffuse="0.5 0.5 0.5"
           specular="0 0 0" castshadow="false"/>

    <!-- White work surface, top at z = 0; bit 1 so nothing of ours collides with it. -->
    <geom name="table" type="box" pos="0 0.25 -0.01" size="1.2 0.8 0.01" material="white"
          contype="1" conaffinity="1"/>
    <!-- Grey vertical backplane behind the arms; its front face is at y = -0.05. -->
    <geom name="backplane" type="box" pos="0 -0.06 0.2" size="1.0 0.01 0.2" material="grey"
          contype="0" conaffinity="0"/>

    <!-- Left arm: shoulder at x = -arm_separation/2, a few cm above the table. -->
    <body name="left_upper_arm" pos="-${shoulder_x} 0 0.04">
      <joint name="left_shoulder" class="arm_joint" axis="0 0 -1" range="-75 75"/>
      <geom name="left_shoulder_mount" type="cylinder" size="0.02 0.02" pos="0 -0.025 0"
            material="dark" contype="0" conaffinity="0" density="100"/>
      <geom name="left_upper_arm_geom" class="link" fromto="0 0 0 0 ${upper_arm_length} 0"/>
      <body name="left_forearm" pos="0 ${upper_arm_length} 0">
        <joint name="left_elbow" class="arm_joint" axis="0 0 -1" range="0 135"/>
        <geom name="left_forearm_geom" class="link" fromto="0 0 0 0 ${forearm_length} 0"/>
        <!-- Green fingertip blob, above the arm so the camera always sees it. -->
        <geom name="left_marker" class="marker" pos="0 ${forearm_length} 0.03"/>
        <site name="left_fingertip" pos="0 ${forearm_length} 0.03" size="0.005"/>
        <!-- Touch probe at arm height (z = 0.04), where it meets objects 0.06 m tall. -->
        <geom name="left_probe" class="probe" pos="0 ${forearm_length} 0"/>
        <site name="left_probe_site" type="sphere" pos="0 ${forearm_length} 0" size="0.016"
              rgba="0 0 0 0"/>
      </body>
    </body>

    <!-- Right arm: the mirror image (axes +z) so that positive angles also bend inward. -->
    <body name="right_upper_arm" pos="${shoulder_x} 0 0.04">
      <joint name="right_shoulder" class="arm_joint" axis="0 0 1" range="-75 75"/>
      <geom name="right_shoulder_mount" type="cylinder" size="0.02 0.02" pos="0 -0.025 0"
            material="dark" contype="0" conaffinity="0" density="100"/>
      <geom name="right_upper_arm_geom" class="link" fromto="0 0 0 0 ${upper_arm_length} 0"/>
      <body name="right_forearm" pos="0 ${upper_arm_length} 0">
        <joint name="right_elbow" class="arm_joint" axis="0 0 1" range="0 135"/>
        <geom name="right_forearm_geom" class="link" fromto="0 0 0 0 ${forearm_length} 0"/>
        <geom name="right_marker" class="marker" pos="0 ${forearm_length} 0.03"/>
        <site name="right_fingertip" pos="0 ${forearm_length} 0.03" size="0.005"/>
        <geom name="right_probe" class="probe" pos="0 ${forearm_length} 0"/>
        <site name="right_probe_site" type="sphere" pos="0 ${forearm_length} 0" size="0.016"
              rgba="0 0 0 0"/>
      </body>
    </body>

    <!-- Pan/tilt camera above the work area. Inertia sits on the joint axes (no gravity torque);
         the visible housing is tiny, non-colliding and above the lens. -->
    <body name="eye_mount" pos="0 ${camera_y} ${camera_height}">
      <body name="eye_pan_link">
        <inertial pos="0 0 0" mass="0.05" diaginertia="1e-5 1e-5 1e-5"/>
        <joint name="eye_pan" class="eye_joint" axis="0 -1 0"
               range="-${eye_pan_range_deg} ${eye_pan_range_deg}"/>
        <body name="eye_tilt_link">
          <inertial pos="0 0 0" mass="0.05" diaginertia="1e-5 1e-5 1e-5"/>
          <joint name="eye_tilt" class="eye_joint" axis="1 0 0"
                 range="-${eye_tilt_range_deg} ${eye_tilt_range_deg}"/>
          <geom name="eye_housing" type="box" size="0.015 0.015 0.01" pos="0 0 0.03"
                material="dark" contype="0" conaffinity="0" mass="0"/>
          <!-- MuJoCo cameras look along their -z with +y up: straight down, image up = +y. -->
          <camera name="eye" pos="0 0 0" fovy="${camera_fovy}"/>
        </body>
      </body>
    </body>

    <!-- Three green objects, mocap so experiments place them; parked far out of view. -->
    <body name="object0" mocap="true" pos="5 0 0.03">
      <geom name="object0_geom" class="object"/>
    </body>
    <body name="object1" mocap="true" pos="5.2 0 0.03">
      <geom name="object1_geom" class="object"/>
    </body>
    <body name="object2" mocap="true" pos="5.4 0 0.03">
      <geom name="object2_geom" class="object"/>
    </body>
  </worldbody>

  <actuator>
    <position name="left_shoulder_servo" class="arm_servo" joint="left_shoulder"
              ctrlrange="-1.3089969389957472 1.3089969389957472"/>
    <position name="left_elbow_servo" class="arm_servo" joint="left_elbow"
              ctrlrange="0 2.356194490192345"/>
    <position name="right_shoulder_servo" class="arm_servo" joint="right_shoulder"
              ctrlrange="-1.3089969389957472 1.3089969389957472"/>
    <position name="right_elbow_servo" class="arm_servo" joint="right_elbow"
              ctrlrange="0 2.356194490192345"/>
    <position name="eye_pan_servo" class="eye_servo" joint="eye_pan"
              ctrlrange="-${eye_pan_range_rad} ${eye_pan_range_rad}"/>
    <position name="eye_tilt_servo" class="eye_servo" joint="eye_tilt"
              ctrlrange="-${eye_tilt_range_rad} ${eye_tilt_range_rad}"/>
  </actuator>

  <sensor>
    <touch name="left_touch" site="left_probe_site"/>
    <touch name="right_touch" site="right_probe_site"/>
  </sensor>
</mujoco>
