#pragma once
// The iCub hand as paper 000's Alg. 2 sees it (learning/grasping/power_grasp.h): the 8 grasp
// joints, the hand group's 1-8 (thumb oppose, proximal and distal; index and middle proximal and
// distal; the coupled ring and little finger), each stopped by its digit's fingertip sensor (the
// ring and little fingertips both stop the pinky joint); the palm sensor sets the reflex off;
// abduction (0) is held open.

#include <string>

#include "learning/grasping/power_grasp.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments::grasping {

inline learning::grasping::HandLayout icub_hand_layout(bool right) {
  namespace n = sim::icub_names;
  const std::string side = right ? "right_" : "left_";
  const std::vector<std::string> thumb{side + "thumb_tip"}, index{side + "index_tip"},
      middle{side + "middle_tip"}, pinky{side + "ring_tip", side + "little_tip"};
  return {right ? n::kRightHand : n::kLeftHand,
          {1, 2, 3, 4, 5, 6, 7, 8},
          {thumb, thumb, thumb, index, index, middle, middle, pinky},
          {side + "palm"},
          {0}};
}

}  // namespace ontogeny::experiments::grasping
