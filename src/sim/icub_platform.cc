#include "sim/icub_platform.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <numbers>
#include <set>

#include "core/check.h"
#include "sim/model_template.h"

namespace ontogeny::sim {

namespace {

// Servo gains by joint class, N m/rad (models/icub/icub_platform.xml explains the design).
constexpr double kArmKp = 45.0;    // neck and arms
constexpr double kEyeKp = 18.0;    // eyes_tilt, eyes_version, eyes_vergence
constexpr double kFingerKp = 0.9;  // hands

bool is_eye(const std::string& group) { return group == icub_names::kEyes; }

double servo_kp(const std::string& group) {
  if (is_eye(group)) return kEyeKp;
  if (group == icub_names::kLeftHand || group == icub_names::kRightHand) return kFingerKp;
  return kArmKp;
}

std::string joint_list() {
  std::string out;
  for (const auto& j : kIcubJoints) {
    if (!out.empty()) out += ", ";
    out += j.joint;
  }
  return out;
}

bool is_locked(const IcubPlatformParams& p, const std::string& joint) {
  return std::find(p.locked_joints.begin(), p.locked_joints.end(), joint) != p.locked_joints.end();
}

// The object files as mocap bodies, parked (parked_object_position).
std::string parked_objects(const std::vector<ObjectModel>& objects) {
  std::string out;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Eigen::Vector3d p = parked_object_position(static_cast<int>(i));
    std::string body = objects[i].body_xml;
    body.insert(body.find('>'), " mocap=\"true\" pos=\"" + template_number(p.x()) + " " +
                                    template_number(p.y()) + " " + template_number(p.z()) + "\"");
    out += "    " + body + "\n";
  }
  return out;
}

// The cover of one hand (IcubPlatformParams::hand_cover): nothing for "plain"; for "bright", a
// white emissive shell, visual only and massless, 1.5 mm proud of the hand's block on its back,
// its edges and its ends, leaving the palm face (`back` is the sign along the hand frame's y of
// the back's normal) its skin.
std::string hand_cover_geoms(const std::string& cover, const std::string& side, double back) {
  if (cover != "bright") return "";
  return fmt::format(
      R"(<geom name="{}_hand_cover" type="box" pos="0 {} -0.03" size="0.0265 0.0095 0.0315" )"
      R"(material="bright" contype="0" conaffinity="0" density="0"/>)",
      side, template_number(back * 0.001));
}

}  // namespace

std::string IcubPlatformParams::validate() const {
  for (const std::string& problem : {
           check_range("upper_arm_length", upper_arm_length, 0.05, 0.5),
           check_range("forearm_length", forearm_length, 0.05, 0.5),
           check_range("arm_link_scale", arm_link_scale, 0.5, 2.0),
           check_range("image_width", image_width, 8, 4096),
           check_range("image_height", image_height, 8, 4096),
           check_range("camera_fovy", camera_fovy, 10.0, 120.0),
           check_range("timestep", timestep, 0.0001, 0.01),
           check_range("control_period", control_period, timestep, 1.0),
       }) {
    if (!problem.empty()) return problem;
  }
  std::set<std::string> seen;
  for (const std::string& name : locked_joints) {
    const bool known = std::any_of(std::begin(kIcubJoints), std::end(kIcubJoints),
                                   [&](const IcubJoint& j) { return name == j.joint; });
    if (!known) {
      return "locked_joints: '" + name + "' is not a joint of the iCub platform; its joints are " +
             joint_list();
    }
    if (!seen.insert(name).second) return "locked_joints: '" + name + "' is listed twice";
  }
  if (hand_cover != "plain" && hand_cover != "bright") {
    return "hand_cover: '" + hand_cover + "' is not one of plain, bright";
  }
  std::set<std::string> names;
  for (const ObjectModel& o : objects) {
    if (!names.insert(o.name).second) return "objects: '" + o.name + "' is listed twice";
  }
  return "";
}

std::unique_ptr<MujocoBody> make_icub_platform(const IcubPlatformParams& p) {
  // The params come from code or from config the experiment has validated (require_valid), so
  // a problem is the caller's bug.
  const std::string problem = p.validate();
  ONTOGENY_CHECK(problem.empty(), "iCub platform: {}", problem);
  std::map<std::string, std::string> values = {
      {"upper_arm_length", template_number(p.arm_link_scale * p.upper_arm_length)},
      {"forearm_length", template_number(p.arm_link_scale * p.forearm_length)},
      {"camera_fovy", template_number(p.camera_fovy)},
      {"timestep", template_number(p.timestep)},
      {"contact", p.contacts ? "enable" : "disable"},
  };
  // Per joint: home angle (not for the eyes, which start at zero), and the servo either in the
  // actuator (free) or in a joint spring toward home (locked: the actuator's ctrl has no effect).
  for (const auto& j : kIcubJoints) {
    const std::string name = j.joint;
    const double kp = servo_kp(j.group);
    const bool locked = is_locked(p, name);
    if (!is_eye(j.group)) values[name + "_home"] = template_number(j.home_deg);
    values[name + "_kp"] = template_number(locked ? 0.0 : kp);
    values[name + "_stiffness"] = template_number(locked ? kp : 0.0);
  }
  values["objects"] = parked_objects(p.objects);
  values["l_hand_cover"] = hand_cover_geoms(p.hand_cover, "l", +1.0);
  values["r_hand_cover"] = hand_cover_geoms(p.hand_cover, "r", -1.0);
  const std::string xml =
      render_model_template(models_dir() / "icub" / "icub_platform.xml", values);

  BodySpec spec;
  for (const char* group : icub_names::kGroups) {
    JointGroupSpec g{group, {}};
    for (const auto& j : kIcubJoints) {
      if (std::string(j.group) == group && !is_locked(p, j.joint)) g.joints.push_back(j.joint);
    }
    if (!g.joints.empty()) spec.groups.push_back(std::move(g));
  }
  spec.cameras = {{icub_names::kLeftCamera, p.image_width, p.image_height},
                  {icub_names::kRightCamera, p.image_width, p.image_height}};
  spec.touch_sensors.assign(std::begin(icub_names::kTouchSensors),
                            std::end(icub_names::kTouchSensors));
  spec.frames = {icub_names::kLeftPalmSite, icub_names::kRightPalmSite, icub_names::kLeftEyeSite};
  spec.control_period = p.control_period;
  return MujocoBody::from_xml(xml, spec);
}

void hang_icub_arms(MujocoBody& body) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  for (const char* group : {icub_names::kLeftArm, icub_names::kRightArm}) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(body.joint_group(group).size());
    q[1] = 10.0 * kDeg;  // shoulder roll: clear of the body
    q[3] = 6.0 * kDeg;   // elbow at its lower limit
    body.world().set_joint_positions(group, q);
  }
  body.advance(0.5);
}

}  // namespace ontogeny::sim
