#pragma once
// Is what I see my hand? (paper 000 Sec. III; ../shared/specs/paper000-rest.md §4.11) [P: "The
// system utilises the proprioception of its arm joints and the hand regard associations it has
// learned to identify the hand position in the visual space ... if the position matches or is
// very close to the object's position, what is visually perceived is the hand"; R mechanics].
//
// The arm's encoders give the hand's place in K (forward kinematics, learning/reaching/
// arm_kinematics.h); the hand-regard link nearest it (learning/reaching/gaze_reach.h, within
// link_radius_m) gives the gaze at which the hand was seen there: the predicted hand gaze. A thing
// seen at a retina pixel is converted to gaze by the camera's geometry (the inverse of a
// saccade: a pixel right of / below the centre lies at lower yaw / pitch), and it is the hand when
// its gaze lies within match_deg (yaw, pitch) of some arm's predicted hand gaze.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "body/image.h"
#include "learning/reaching/gaze_reach.h"

namespace ontogeny::learning::recognition {

struct HandAssociationOptions {
  double match_deg = 3.0;        // [O] recognition.hand_match_deg
  double link_radius_m = 0.03;   // [O] a link this near the hand in K predicts its gaze
  std::string validate() const;  // "" or a message naming the field
};

// The gaze (yaw, pitch; the fixation's vergence) of `pixel` while the eyes fixate `fixation`
// with `camera` (the left eye's). A camera without a positive focal length is a failed check.
reaching::Gaze gaze_of_pixel(const reaching::Gaze& fixation, const Eigen::Vector2d& pixel,
                             const body::CameraIntrinsics& camera);

// Angular distance over (yaw, pitch), degrees; vergence is not compared.
double gaze_distance_deg(const reaching::Gaze& a, const reaching::Gaze& b);

// Where one arm's hand, at `hand_k` (K, m), is expected to be seen; nullopt if no hand-regard
// link lies within the radius (the hand was never seen near there).
std::optional<reaching::Gaze> predicted_hand_gaze(const reaching::GazeReach& arm,
                                                  const Eigen::Vector3d& hand_k,
                                                  const HandAssociationOptions& options = {});

// Whether a thing seen at `seen` is the hand: within match_deg of some predicted hand gaze.
bool is_hand(const reaching::Gaze& seen,
             const std::vector<std::optional<reaching::Gaze>>& predicted,
             const HandAssociationOptions& options = {});

}  // namespace ontogeny::learning::recognition
