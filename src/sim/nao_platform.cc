#include "sim/nao_platform.h"

#include <algorithm>
#include <locale>
#include <map>
#include <set>
#include <sstream>

#include "core/check.h"
#include "sim/model_template.h"

namespace ontogeny::sim {

namespace {

// Servo gain of every joint, N m/rad (models/nao/nao_platform.xml explains the design).
constexpr double kServoKp = 9.0;

std::string joint_list() {
  std::string out;
  for (const auto& h : kNaoHomeDeg) out += (out.empty() ? "" : ", ") + std::string(h.joint);
  return out;
}

bool is_locked(const NaoPlatformParams& p, const std::string& joint) {
  return std::find(p.locked_joints.begin(), p.locked_joints.end(), joint) != p.locked_joints.end();
}

}  // namespace

std::string NaoPlatformParams::validate() const {
  for (const std::string& problem : {
           check_range("arm_link_scale", arm_link_scale, 0.3, 3.0),
           check_range("image_width", image_width, 8, 4096),
           check_range("image_height", image_height, 8, 4096),
           check_range("control_period", control_period, 0.002, 1.0),
       }) {
    if (!problem.empty()) return problem;
  }
  std::set<std::string> seen;
  for (const std::string& name : locked_joints) {
    const bool known = std::any_of(std::begin(kNaoHomeDeg), std::end(kNaoHomeDeg),
                                   [&](const NaoJointHome& h) { return name == h.joint; });
    if (!known) {
      return "locked_joints: '" + name + "' is not a joint of the NAO platform; its joints are " +
             joint_list();
    }
    if (!seen.insert(name).second) return "locked_joints: '" + name + "' is listed twice";
  }
  return "";
}

std::unique_ptr<MujocoBody> make_nao_platform(const NaoPlatformParams& p) {
  // The params come from code or from config the experiment has validated (require_valid), so
  // a problem is the caller's bug.
  const std::string problem = p.validate();
  ONTOGENY_CHECK(problem.empty(), "NAO platform: {}", problem);
  // Arm link vectors, scaled as a whole so the arm's shape is kept.
  const double s = p.arm_link_scale;
  std::map<std::string, std::string> values = {
      {"upper_arm_length", template_number(s * kNaoUpperArmLength)},
      {"elbow_offset_y", template_number(s * kNaoElbowOffsetY)},
      {"forearm_length", template_number(s * kNaoForearmLength)},
      {"hand_length", template_number(s * kNaoHandLength)},
      {"arm_tip_offset", template_number(s * kNaoArmTipOffset)},
      {"arm_tip_material", p.arm_tip_marker_visible ? "green" : "robot"},
  };
  // Per joint: home angle, and the servo either in the actuator (free) or in a joint spring
  // toward home (locked: the actuator's ctrl then has no effect).
  for (const auto& h : kNaoHomeDeg) {
    const std::string j = h.joint;
    const bool locked = is_locked(p, j);
    values[j + "_home"] = template_number(h.home_deg);
    values[j + "_kp"] = template_number(locked ? 0.0 : kServoKp);
    values[j + "_stiffness"] = template_number(locked ? kServoKp : 0.0);
  }
  const std::string xml = render_model_template(models_dir() / "nao" / "nao_platform.xml", values);

  namespace n = nao_names;
  BodySpec spec;
  auto add_group = [&](const char* name, const char* const* joints, int count) {
    JointGroupSpec g{name, {}};
    for (int i = 0; i < count; ++i) {
      if (!is_locked(p, joints[i])) g.joints.push_back(joints[i]);
    }
    if (!g.joints.empty()) spec.groups.push_back(std::move(g));
  };
  add_group(n::kHead, n::kHeadJoints, n::kHeadJointCount);
  add_group(n::kRightArm, n::kArmJoints, n::kArmJointCount);
  spec.cameras = {{n::kTopCamera, p.image_width, p.image_height}};
  spec.frames = {n::kArmTipSite};
  spec.control_period = p.control_period;
  return MujocoBody::from_xml(xml, spec);
}

}  // namespace ontogeny::sim
