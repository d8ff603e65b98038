#pragma once
// The keys of `grasping`, each bound once to the field it sets (core/keys.h).

#include <cstdint>
#include <string>

#include "core/keys.h"
#include "learning/grasping/power_grasp.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments::grasping {

struct GraspingSettings {
  std::int64_t seed = 1;
  // The toys: every object file (sim/object_file.h) in this folder; "" is models/icub/toys
  // (paper 000's ball, cube and hammer).
  std::string objects_dir;
  // The platform's own four toys (`saccades`' stimuli): "away", off the table, or "table", left
  // standing in view on it (before; the hand at home is clear of them either way).
  std::string platform_toys = "away";
  std::string hand = "right";  // or "left"
  int grasps_per_toy = 20;     // Table IV's protocol (the paper does not say how many; ours)
  // The experimenter's hand is not a robot's: each placement is off by a uniform draw of up to
  // this much along each palm axis, m, and turned by up to rotation_jitter_deg about the palm
  // normal. Ours: the paper only says the object was centred in the palm.
  double position_jitter = 0.001;
  double rotation_jitter_deg = 5.0;
  // m from the palm's centre towards the fingers where the toy's centre is held (0: the palm's
  // centre; 0.03: the fingers' base line). Ours: "centred in the palm" does not say.
  double along_fingers = 0.031;
  double press = 0.002;  // m the toy's surface is pressed into the palm as it is held out
  // A toy with a handle is held with the handle oblique across the palm, its thumb-side end
  // turned this far towards the fingers, deg, as a power grip holds a tool (Napier 1956); toys
  // without one, and 0, straight across. Ours: the paper says only "centred in the palm".
  double handle_angle_deg = 22.5;
  // Before each hold the experimenter takes the toy away and waits this long, s, while the free
  // arm settles back from the last squeeze; 0 holds the next toy where the last grasp left the
  // hand. Ours: the paper does not say how its grasps followed each other.
  double settle_seconds = 1.0;
  learning::grasping::PowerGraspOptions grasp;
  sim::IcubPlatformParams robot;

  void bind(core::Keys& keys);
};

}  // namespace ontogeny::experiments::grasping
