#pragma once
// The keys of `handeye`, each bound once to the field it sets (core/keys.h).

#include <cstdint>
#include <string>
#include <vector>

#include "core/keys.h"
#include "learning/handeye/hand_eye_learner.h"
#include "learning/handeye/visual_system.h"
#include "sim/handeye_platform.h"

namespace ontogeny::experiments::handeye {

struct HandEyeSettings {
  std::int64_t seed = 1;
  sim::HandEyePlatformParams robot;
  std::string arms = "both";  // which arms learn: left, right, both
  int movements = 200;        // per arm
  int test_every = 20;
  int test_positions = 10;
  int babble_movements = 300;
  int refinements = 150;
  int toys = 3;
  learning::handeye::VisualSystemOptions vision;
  // Maps and learning; the arm and its touch sensor are set per arm.
  learning::handeye::HandEyeOptions learner;

  void bind(core::Keys& keys);
  // The arms that learn, in the order they learn.
  std::vector<std::string> sides() const;
};

}  // namespace ontogeny::experiments::handeye
