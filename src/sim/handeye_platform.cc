#include "sim/handeye_platform.h"

#include <cmath>
#include <locale>
#include <map>
#include <sstream>

#include "core/check.h"
#include "sim/model_template.h"

namespace ontogeny::sim {

std::string HandEyePlatformParams::validate() const {
  for (const std::string& problem : {
           check_range("upper_arm_length", upper_arm_length, 0.05, 1.0),
           check_range("forearm_length", forearm_length, 0.05, 1.0),
           check_range("arm_separation", arm_separation, 0.05, 2.0),
           check_range("camera_height", camera_height, 0.3, 5.0),
           check_range("camera_y", camera_y, -1.0, 2.0),
           check_range("camera_fovy", camera_fovy, 5.0, 150.0),
           check_range("object_radius", object_radius, 0.005, 0.2),
           check_range("eye_pan_range_deg", eye_pan_range_deg, 0.5, 80.0),
           check_range("eye_tilt_range_deg", eye_tilt_range_deg, 0.5, 80.0),
           check_range("image_width", image_width, 8, 4096),
           check_range("image_height", image_height, 8, 4096),
           check_range("control_period", control_period, 0.002, 1.0),
       }) {
    if (!problem.empty()) return problem;
  }
  return "";
}

std::unique_ptr<MujocoBody> make_handeye_platform(const HandEyePlatformParams& p) {
  // The params come from code or from config the experiment has validated (require_valid), so
  // a problem is the caller's bug.
  const std::string problem = p.validate();
  ONTOGENY_CHECK(problem.empty(), "hand-eye platform: {}", problem);
  const double deg = M_PI / 180.0;
  const std::map<std::string, std::string> values = {
      {"upper_arm_length", template_number(p.upper_arm_length)},
      {"forearm_length", template_number(p.forearm_length)},
      {"shoulder_x", template_number(0.5 * p.arm_separation)},
      {"camera_height", template_number(p.camera_height)},
      {"camera_y", template_number(p.camera_y)},
      {"camera_fovy", template_number(p.camera_fovy)},
      {"object_radius", template_number(p.object_radius)},
      {"eye_pan_range_deg", template_number(p.eye_pan_range_deg)},
      {"eye_tilt_range_deg", template_number(p.eye_tilt_range_deg)},
      {"eye_pan_range_rad", template_number(p.eye_pan_range_deg * deg)},
      {"eye_tilt_range_rad", template_number(p.eye_tilt_range_deg * deg)},
  };
  const std::string xml = render_model_template(models_dir() / "handeye" / "platform.xml", values);

  namespace n = handeye_names;
  BodySpec spec;
  spec.groups = {{n::kLeftArm, {n::kLeftShoulder, n::kLeftElbow}},
                 {n::kRightArm, {n::kRightShoulder, n::kRightElbow}},
                 {n::kEye, {n::kEyePan, n::kEyeTilt}}};
  spec.cameras = {{n::kEyeCamera, p.image_width, p.image_height}};
  spec.touch_sensors = {n::kLeftTouch, n::kRightTouch};
  spec.frames = {n::kLeftFingertipSite, n::kRightFingertipSite};
  spec.control_period = p.control_period;
  return MujocoBody::from_xml(xml, spec);
}

}  // namespace ontogeny::sim
