#include "sim/scaffolding_platform.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/check.h"
#include "sim/model_template.h"

namespace ontogeny::sim {

namespace n = scaffolding_names;

namespace {

// The sensor frame in the hand body's frame (the site's xyaxes in the template).
Eigen::Matrix3d R_hand_sensor() {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, 1, 0);
  R.col(1) = Eigen::Vector3d(1, 0, 0);
  R.col(2) = Eigen::Vector3d(0, 0, -1);
  return R;
}

std::string vec3(const Eigen::Vector3d& v) {
  return template_number(v.x()) + " " + template_number(v.y()) + " " + template_number(v.z());
}

std::string check_finite(const char* field, const Eigen::Vector3d& v, double limit) {
  if (!v.allFinite() || v.cwiseAbs().maxCoeff() > limit) {
    std::ostringstream msg;
    msg << field << " = (" << v.transpose() << ") is out of range; expected components within +-"
        << limit;
    return msg.str();
  }
  return "";
}

}  // namespace

std::string ScaffoldingPlatformParams::validate() const {
  for (const std::string& problem : {
           check_range("image_width", image_width, 8, 2048),
           check_range("image_height", image_height, 8, 2048),
           check_range("camera_deg_per_pixel", camera_deg_per_pixel, 0.01, 2.0),
           check_range("camera_deg_per_pixel * image_height", camera_deg_per_pixel * image_height,
                       1.0, 150.0),
           check_finite("camera_position", camera_position, 10.0),
           check_finite("camera_target", camera_target, 10.0),
           check_finite("cable_force", cable_force_W, 100.0),
           check_finite("cable_point", cable_point_S, 0.5),
           check_finite("cable_moment", cable_moment_W, 10.0),
           check_range("cable_stiffness", cable_stiffness, 0.0, 1000.0),
           check_range("cable_rest_length", cable_rest_length, 0.0, 5.0),
           check_finite("cable_anchor", cable_anchor_F, 1.0),
           check_range("ft_drift_force_per_hour", ft_drift_force_per_hour, 0.0, 100.0),
           check_range("ft_drift_moment_per_hour", ft_drift_moment_per_hour, 0.0, 10.0),
           check_range("timestep", timestep, 1e-4, 0.002),
           check_range("control_period", control_period, timestep, 1.0),
       }) {
    if (!problem.empty()) return problem;
  }
  if ((camera_target - camera_position).norm() < 1e-3) {
    return "camera_target must differ from camera_position";
  }
  const Eigen::Vector3d forward = (camera_target - camera_position).normalized();
  if (std::abs(forward.z()) > 0.999) {
    return "the camera must not look straight up or down (its image x axis is horizontal)";
  }
  if (const std::string problem = range.validate(); !problem.empty()) return "range." + problem;
  std::set<std::string> names;
  for (const PlacedObject& o : objects) {
    if (!names.insert(o.model.name).second) {
      return "objects: '" + o.model.name + "' is placed twice";
    }
    if (!o.p_W.allFinite() || !std::isfinite(o.yaw_deg)) {
      return "objects: '" + o.model.name + "' has a non-finite pose";
    }
  }
  return "";
}

std::unique_ptr<MujocoBody> make_scaffolding_platform(const ScaffoldingPlatformParams& p) {
  // The params come from code or from config the experiment has validated (require_valid), so
  // a problem is the caller's bug.
  const std::string problem = p.validate();
  ONTOGENY_CHECK(problem.empty(), "scaffolding platform: {}", problem);
  // The camera looks along its -z with y up: x = forward x world up, y = x x forward.
  const Eigen::Vector3d forward = (p.camera_target - p.camera_position).normalized();
  const Eigen::Vector3d x = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = x.cross(forward);

  // Each object: its body with pose and a free joint.
  std::string objects;
  for (const PlacedObject& o : p.objects) {
    std::string body = o.model.body_xml;
    const std::size_t tag_end = body.find('>');
    const std::string pose =
        " pos=\"" + vec3(o.p_W) + "\" euler=\"0 0 " + template_number(o.yaw_deg) + "\"";
    body.insert(tag_end, pose);
    body.insert(body.find('>') + 1, "<freejoint name=\"" + o.model.name + "/free\"/>");
    objects += "    " + body + "\n";
  }

  const std::map<std::string, std::string> values = {
      {"timestep", template_number(p.timestep)},
      {"camera_pos", vec3(p.camera_position)},
      {"camera_xyaxes", vec3(x) + " " + vec3(y)},
      {"camera_fovy", template_number(p.camera_deg_per_pixel * p.image_height)},
      {"objects", objects},
  };
  const std::string xml =
      render_model_template(models_dir() / "scaffolding" / "scaffolding_platform.xml", values);

  BodySpec spec;
  spec.groups = {{n::kArm, {std::begin(n::kArmJoints), std::end(n::kArmJoints)}},
                 {n::kHand, {std::begin(n::kHandJoints), std::end(n::kHandJoints)}}};
  spec.cameras = {{n::kRangeCamera, p.image_width, p.image_height}};
  const Eigen::Vector3d drift_direction = Eigen::Vector3d(1.0, -1.0, 1.0).normalized();
  spec.force_torque_sensors = {{n::kWristForceTorque, "wrist_ft_force", "wrist_ft_torque",
                                drift_direction * p.ft_drift_force_per_hour / 3600.0,
                                drift_direction * p.ft_drift_moment_per_hour / 3600.0}};
  spec.frames = {n::kWristFtSite, n::kPalmSite};
  spec.frames.insert(spec.frames.end(), std::begin(n::kFingerSites), std::end(n::kFingerSites));
  spec.control_period = p.control_period;
  auto body = MujocoBody::from_xml(xml, spec);
  const Eigen::Vector3d exit_B = R_hand_sensor() * p.cable_point_S;
  body->world().set_body_wrench(n::kCableWrench, n::kHandBody, p.cable_force_W, p.cable_moment_W,
                                exit_B);
  if (p.cable_stiffness > 0.0) {
    body->world().set_body_spring(n::kCableTension, n::kHandBody, "forearm", p.cable_anchor_F,
                                  p.cable_stiffness, p.cable_rest_length, exit_B);
  }
  return body;
}

void set_caregiver_wrench(MujocoBody& body, const Eigen::Vector3d& f_W,
                          const Eigen::Vector3d& m_W) {
  body.world().set_body_wrench(n::kCaregiverWrench, n::kHandBody, f_W, m_W);
}

void clear_caregiver_wrench(MujocoBody& body) {
  body.world().clear_body_wrench(n::kCaregiverWrench);
}

std::vector<WorldProbe::Contact> hand_object_contacts(const MujocoBody& body,
                                                      const std::string& object) {
  const std::set<std::string> hand(std::begin(n::kHandGeoms), std::end(n::kHandGeoms));
  std::vector<WorldProbe::Contact> out;
  for (WorldProbe::Contact c : body.world().contacts()) {
    if (hand.count(c.geom2) && c.body1 == object) {
      std::swap(c.geom1, c.geom2);
      std::swap(c.body1, c.body2);
    }
    if (hand.count(c.geom1) && c.body2 == object) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace ontogeny::sim
