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
  // Maps and learning; the arm and its touch sensor are set per arm. Its enum choices are read
  // from the three strings below (learner_options()).
  learning::handeye::HandEyeOptions learner;
  std::string target_draw = "hsm_tour";  // learning.targets: hsm_tour | uniform
  std::string ignore_test =
      "covering_pair";  // learning.ignore_test: covering_pair | field_pair | radii
  std::string reach_merge =
      "linked_readings";  // learning.reach_merge: linked_readings | hsm_fields

  void bind(core::Keys& keys);
  // `learner` with the choices above applied.
  learning::handeye::HandEyeOptions learner_options() const;
  // The arms that learn, in the order they learn.
  std::vector<std::string> sides() const;
};

}  // namespace ontogeny::experiments::handeye
