#include "sim/mujoco_body.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <utility>

#include "core/check.h"
#include "core/profile.h"
#include "sim/body_watch.h"
#include "sim/mjcf_compiler.h"
#include "sim/offscreen_renderer.h"

namespace ontogeny::sim {

namespace {

// Joint speeds above this (rad/s or m/s) mean the simulation has blown up, not that it moves.
constexpr double kAbsurdSpeed = 1e3;

const char* warning_name(int i) {
  switch (i) {
    case mjWARN_INERTIA:
      return "INERTIA (singular inertia matrix)";
    case mjWARN_CONTACTFULL:
      return "CONTACTFULL (too many contacts)";
    case mjWARN_CNSTRFULL:
      return "CNSTRFULL (too many constraints)";
    case mjWARN_VGEOMFULL:
      return "VGEOMFULL (too many visual geoms)";
    case mjWARN_BADQPOS:
      return "BADQPOS (bad number in qpos)";
    case mjWARN_BADQVEL:
      return "BADQVEL (bad number in qvel)";
    case mjWARN_BADQACC:
      return "BADQACC (bad number in qacc)";
    case mjWARN_BADCTRL:
      return "BADCTRL (bad number in ctrl)";
    default:
      return "unknown";
  }
}

std::string join(const std::vector<std::string>& names) {
  if (names.empty()) return "(none)";
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::vector<std::string> model_names(const mjModel* m, mjtObj type, int count) {
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) {
    const char* n = mj_id2name(m, type, i);
    if (n && *n) names.emplace_back(n);
  }
  return names;
}

int count_of(const mjModel* m, mjtObj type) {
  switch (type) {
    case mjOBJ_BODY:
      return m->nbody;
    case mjOBJ_JOINT:
      return m->njnt;
    case mjOBJ_GEOM:
      return m->ngeom;
    case mjOBJ_SITE:
      return m->nsite;
    case mjOBJ_CAMERA:
      return m->ncam;
    case mjOBJ_SENSOR:
      return m->nsensor;
    default:
      return 0;
  }
}

struct Group {
  body::JointGroupInfo info;
  std::vector<int> qpos_adr;
  std::vector<int> dof_adr;
  std::vector<int> actuator;
  Eigen::VectorXd setpoint;
  Eigen::VectorXd rate;                    // rad/s; zero when position-commanded
  Eigen::VectorXd ctrl_lower, ctrl_upper;  // joint range intersected with ctrlrange
};

struct Camera {
  CameraSpec spec;
  int id = -1;
};

struct Sensor {
  std::string name;
  int adr = -1;
};

// A spring from an anchor (a point of another body, or of the world) to a point of a body: it
// pulls (never pushes) with stiffness * (length - rest_length) once stretched past its rest
// length, and pulls the anchor's body back as much.
struct Spring {
  int anchor_body = -1;  // -1: the anchor is fixed in the world
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // in the anchor body's frame (or world)
  double stiffness = 0.0;  // N/m; 0: no spring
  double rest_length = 0.0;
};

struct Wrench {
  std::string label;
  int body = -1;
  Eigen::Vector3d f_W, m_W, p_B;
  Spring spring = {};
};

// The spring's pull on a body point at p_W, from its anchor at anchor_W.
Eigen::Vector3d spring_force(const Spring& s, const Eigen::Vector3d& anchor_W,
                             const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d d = anchor_W - p_W;
  const double length = d.norm();
  if (s.stiffness == 0.0 || length <= s.rest_length || length == 0.0) {
    return Eigen::Vector3d::Zero();
  }
  return s.stiffness * (length - s.rest_length) * d / length;
}

struct ForceTorque {
  std::string name;
  int force_adr = -1, torque_adr = -1;
  int site = -1;
  Eigen::Vector3d force_drift_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_drift_per_s = Eigen::Vector3d::Zero();
};

struct Frame {
  std::string name;
  int site = -1;
};

}  // namespace

struct MujocoBody::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  BodySpec spec;
  std::vector<Group> groups;
  std::vector<Camera> cameras;
  std::vector<Sensor> sensors;
  std::vector<ForceTorque> force_torques;
  std::vector<Frame> frames;
  std::vector<Wrench> wrenches;
  std::unique_ptr<OffscreenRenderer> renderer;
  std::vector<std::unique_ptr<ControlObserver>> observers;
  std::uint64_t steps_per_period = 1;
  std::uint64_t steps = 0;
  int warnings_seen[mjNWARNING] = {};

  ~Impl() {
    observers.clear();
    renderer.reset();
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }

  template <class T>
  const T& find(const std::vector<T>& items, std::string_view name, const char* kind) const {
    for (const auto& item : items) {
      if (name_of(item) == name) return item;
    }
    std::vector<std::string> names;
    for (const auto& item : items) names.push_back(name_of(item));
    throw body::UnknownNameError("unknown " + std::string(kind) + " '" + std::string(name) +
                                 "'; this body has: " + join(names));
  }
  template <class T>
  T& find(std::vector<T>& items, std::string_view name, const char* kind) {
    return const_cast<T&>(std::as_const(*this).find(std::as_const(items), name, kind));
  }
  static const std::string& name_of(const Group& g) { return g.info.name; }
  static const std::string& name_of(const Camera& c) { return c.spec.name; }
  static const std::string& name_of(const Sensor& s) { return s.name; }
  static const std::string& name_of(const ForceTorque& s) { return s.name; }
  static const std::string& name_of(const Frame& f) { return f.name; }

  // Id of a model object by name, or UnknownNameError listing those of that kind.
  int id(mjtObj type, std::string_view name, const char* kind) const {
    const int i = mj_name2id(m, type, std::string(name).c_str());
    if (i < 0) {
      throw body::UnknownNameError("the model has no " + std::string(kind) + " '" +
                                   std::string(name) +
                                   "'; it has: " + join(model_names(m, type, count_of(m, type))));
    }
    return i;
  }

  // The Jacobian of site `site` w.r.t. the joints of `g`, world frame (mj_jacSite's columns).
  Eigen::MatrixXd site_jacobian(int site, const Group& g) const {
    const int nv = m->nv;
    std::vector<mjtNum> jacp(3 * nv), jacr(3 * nv);
    mj_jacSite(m, d, jacp.data(), jacr.data(), site);
    Eigen::MatrixXd J(6, g.info.size());
    for (int j = 0; j < g.info.size(); ++j) {
      for (int k = 0; k < 3; ++k) {
        J(k, j) = jacp[k * nv + g.dof_adr[j]];
        J(3 + k, j) = jacr[k * nv + g.dof_adr[j]];
      }
    }
    return J;
  }

  void apply_setpoints() {
    for (const auto& g : groups) {
      for (int j = 0; j < g.info.size(); ++j) d->ctrl[g.actuator[j]] = g.setpoint[j];
    }
  }

  // Writes the persistent wrenches into xfrc_applied (which they own entirely), from the current
  // body poses (xpos, xmat, xipos).
  // The point p_B of body b, in the world.
  Eigen::Vector3d world_point(int b, const Eigen::Vector3d& p_B) const {
    const Eigen::Map<const Eigen::Vector3d> p_WB(d->xpos + 3 * b);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * b);
    return p_WB + R_WB * p_B;
  }

  // Adds force f_W at p_W and moment m_W to body b's xfrc_applied (whose torque is about the
  // body's centre of mass).
  void add_wrench(int b, const Eigen::Vector3d& f_W, const Eigen::Vector3d& m_W,
                  const Eigen::Vector3d& p_W) {
    const Eigen::Map<const Eigen::Vector3d> p_WCom(d->xipos + 3 * b);
    const Eigen::Vector3d torque = m_W + (p_W - p_WCom).cross(f_W);
    for (int k = 0; k < 3; ++k) {
      d->xfrc_applied[6 * b + k] += f_W[k];
      d->xfrc_applied[6 * b + 3 + k] += torque[k];
    }
  }

  // Writes the persistent wrenches into xfrc_applied (which they own entirely), from the current
  // body poses (xpos, xmat, xipos).
  void apply_wrenches() {
    mju_zero(d->xfrc_applied, 6 * m->nbody);
    for (const Wrench& w : wrenches) {
      const Eigen::Vector3d p_W = world_point(w.body, w.p_B);
      const Spring& s = w.spring;
      const Eigen::Vector3d anchor_W =
          s.anchor_body < 0 ? s.anchor : world_point(s.anchor_body, s.anchor);
      const Eigen::Vector3d pull = spring_force(s, anchor_W, p_W);
      add_wrench(w.body, w.f_W + pull, w.m_W, p_W);
      if (s.anchor_body >= 0) add_wrench(s.anchor_body, -pull, Eigen::Vector3d::Zero(), anchor_W);
    }
  }

  // Adds `w`, or replaces the wrench of its label; then the wrenches act at once.
  void set_wrench(Wrench w) {
    auto it = std::find_if(wrenches.begin(), wrenches.end(),
                           [&](const Wrench& x) { return x.label == w.label; });
    if (it == wrenches.end()) {
      wrenches.push_back(std::move(w));
    } else {
      *it = std::move(w);
    }
    forward();
  }

  // Kinematics, then the wrenches at the new poses, then everything else.
  void forward() {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    apply_wrenches();
    mj_forward(m, d);
  }

  void reset_state() {
    mj_resetData(m, d);
    for (auto& g : groups) {
      for (int j = 0; j < g.info.size(); ++j) {
        g.setpoint[j] = std::clamp(d->qpos[g.qpos_adr[j]], g.ctrl_lower[j], g.ctrl_upper[j]);
      }
      g.rate.setZero();
    }
    apply_setpoints();
    forward();
    for (int i = 0; i < mjNWARNING; ++i) warnings_seen[i] = d->warning[i].number;
  }

  // Throws PhysicsError if the step that began at `t_before` left the state untrustworthy.
  void check_state(double t_before) {
    auto fail = [&](const std::string& what) {
      std::ostringstream msg;
      msg << "physics failure in step " << steps << " (body time " << t_before << " s): " << what;
      throw body::PhysicsError(msg.str());
    };
    for (int i = 0; i < mjNWARNING; ++i) {
      if (d->warning[i].number != warnings_seen[i]) {
        warnings_seen[i] = d->warning[i].number;
        fail(std::string("MuJoCo warning ") + warning_name(i) + ", index " +
             std::to_string(d->warning[i].lastinfo) + ": " + last_mujoco_warning());
      }
    }
    for (int i = 0; i < m->nq; ++i) {
      if (!std::isfinite(d->qpos[i])) fail("qpos[" + std::to_string(i) + "] is not finite");
    }
    for (int i = 0; i < m->nv; ++i) {
      if (!std::isfinite(d->qvel[i])) fail("qvel[" + std::to_string(i) + "] is not finite");
      if (!std::isfinite(d->qacc[i])) fail("qacc[" + std::to_string(i) + "] is not finite");
      if (std::abs(d->qvel[i]) > kAbsurdSpeed) {
        fail("qvel[" + std::to_string(i) + "] = " + std::to_string(d->qvel[i]) +
             " exceeds the plausible limit " + std::to_string(kAbsurdSpeed));
      }
    }
  }

  OffscreenRenderer& get_renderer() {
    if (!renderer) {
      int w = 1, h = 1;
      for (const auto& c : cameras) {
        w = std::max(w, c.spec.width);
        h = std::max(h, c.spec.height);
      }
      renderer = std::make_unique<OffscreenRenderer>(m, w, h);
    }
    return *renderer;
  }
};

MujocoBody::MujocoBody(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MujocoBody::~MujocoBody() = default;

std::unique_ptr<MujocoBody> MujocoBody::from_xml(const std::string& mjcf, const BodySpec& spec) {
  install_mujoco_handlers();
  auto impl = std::make_unique<Impl>();
  impl->spec = spec;

  std::string error;
  impl->m = compile_mjcf(mjcf, "ontogeny_model.xml", &error);
  if (!impl->m) throw ModelError("MuJoCo cannot load the model: " + error);
  mjModel* m = impl->m;
  impl->d = mj_makeData(m);  // a failed allocation throws OutOfMemory (mujoco_errors.cc)

  // The control period must be a whole number of physics steps.
  const double ratio = spec.control_period / m->opt.timestep;
  if (!(spec.control_period > 0) || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    throw ModelError("control_period " + std::to_string(spec.control_period) +
                     " s is not a positive multiple of the model timestep " +
                     std::to_string(m->opt.timestep) + " s");
  }
  impl->steps_per_period = static_cast<std::uint64_t>(std::max(1L, std::lround(ratio)));

  // Joint groups: each joint scalar and driven by a position servo.
  const auto joints = model_names(m, mjOBJ_JOINT, m->njnt);
  for (const auto& gs : spec.groups) {
    Group g;
    g.info.name = gs.name;
    g.info.joints = gs.joints;
    const int n = static_cast<int>(gs.joints.size());
    g.info.lower.resize(n);
    g.info.upper.resize(n);
    g.ctrl_lower.resize(n);
    g.ctrl_upper.resize(n);
    g.setpoint.setZero(n);
    g.rate.setZero(n);
    for (int j = 0; j < n; ++j) {
      const std::string& jn = gs.joints[j];
      const int jid = mj_name2id(m, mjOBJ_JOINT, jn.c_str());
      if (jid < 0) {
        throw ModelError("joint group '" + gs.name + "': the model has no joint '" + jn +
                         "'; it has: " + join(joints));
      }
      if (m->jnt_type[jid] != mjJNT_HINGE && m->jnt_type[jid] != mjJNT_SLIDE) {
        throw ModelError("joint group '" + gs.name + "': joint '" + jn +
                         "' is not a hinge or slide joint");
      }
      if (!m->jnt_limited[jid]) {
        throw ModelError("joint group '" + gs.name + "': joint '" + jn + "' has no range");
      }
      int act = -1;
      for (int a = 0; a < m->nu; ++a) {
        if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == jid) act = a;
      }
      // A <position> actuator: fixed gain kp, affine bias -kp * q.
      const bool is_position =
          act >= 0 && m->actuator_gaintype[act] == mjGAIN_FIXED &&
          m->actuator_biastype[act] == mjBIAS_AFFINE && m->actuator_gainprm[act * mjNGAIN] > 0 &&
          m->actuator_biasprm[act * mjNBIAS + 1] == -m->actuator_gainprm[act * mjNGAIN];
      if (!is_position) {
        throw ModelError("joint group '" + gs.name + "': joint '" + jn +
                         "' is not driven by a <position> actuator");
      }
      g.qpos_adr.push_back(m->jnt_qposadr[jid]);
      g.dof_adr.push_back(m->jnt_dofadr[jid]);
      g.actuator.push_back(act);
      g.info.lower[j] = m->jnt_range[2 * jid];
      g.info.upper[j] = m->jnt_range[2 * jid + 1];
      g.ctrl_lower[j] = g.info.lower[j];
      g.ctrl_upper[j] = g.info.upper[j];
      if (m->actuator_ctrllimited[act]) {
        g.ctrl_lower[j] = std::max(g.ctrl_lower[j], m->actuator_ctrlrange[2 * act]);
        g.ctrl_upper[j] = std::min(g.ctrl_upper[j], m->actuator_ctrlrange[2 * act + 1]);
      }
      if (!(g.ctrl_lower[j] < g.ctrl_upper[j])) {
        throw ModelError("joint group '" + gs.name + "': joint '" + jn +
                         "' has an empty range (joint range and actuator ctrlrange disagree?)");
      }
    }
    impl->groups.push_back(std::move(g));
  }

  for (const auto& cs : spec.cameras) {
    const int cid = mj_name2id(m, mjOBJ_CAMERA, cs.name.c_str());
    if (cid < 0) {
      throw ModelError("the model has no camera '" + cs.name +
                       "'; it has: " + join(model_names(m, mjOBJ_CAMERA, m->ncam)));
    }
    if (cs.width <= 0 || cs.height <= 0) {
      throw ModelError("camera '" + cs.name + "': image size " + std::to_string(cs.width) + "x" +
                       std::to_string(cs.height) + " is not positive");
    }
    impl->cameras.push_back({cs, cid});
  }

  for (const auto& sn : spec.touch_sensors) {
    const int sid = mj_name2id(m, mjOBJ_SENSOR, sn.c_str());
    if (sid < 0) {
      throw ModelError("the model has no sensor '" + sn +
                       "'; it has: " + join(model_names(m, mjOBJ_SENSOR, m->nsensor)));
    }
    if (m->sensor_type[sid] != mjSENS_TOUCH) {
      throw ModelError("sensor '" + sn + "' is not a <touch> sensor");
    }
    impl->sensors.push_back({sn, m->sensor_adr[sid]});
  }

  // A force/torque sensor: a <force> and a <torque> sensor on one site.
  for (const auto& fs : spec.force_torque_sensors) {
    auto sensor = [&](const std::string& sn, int type, const char* tag) {
      const int sid = mj_name2id(m, mjOBJ_SENSOR, sn.c_str());
      if (sid < 0) {
        throw ModelError("force/torque sensor '" + fs.name + "': the model has no sensor '" + sn +
                         "'; it has: " + join(model_names(m, mjOBJ_SENSOR, m->nsensor)));
      }
      if (m->sensor_type[sid] != type) {
        throw ModelError("force/torque sensor '" + fs.name + "': sensor '" + sn + "' is not a <" +
                         tag + "> sensor");
      }
      return sid;
    };
    const int f = sensor(fs.force_sensor, mjSENS_FORCE, "force");
    const int t = sensor(fs.torque_sensor, mjSENS_TORQUE, "torque");
    if (m->sensor_objid[f] != m->sensor_objid[t]) {
      throw ModelError("force/torque sensor '" + fs.name + "': sensors '" + fs.force_sensor +
                       "' and '" + fs.torque_sensor + "' are on different sites");
    }
    impl->force_torques.push_back({fs.name, m->sensor_adr[f], m->sensor_adr[t],
                                   m->sensor_objid[f], fs.force_drift_per_s,
                                   fs.torque_drift_per_s});
  }

  for (const auto& fs : spec.frames) {
    const int sid = mj_name2id(m, mjOBJ_SITE, fs.c_str());
    if (sid < 0) {
      throw ModelError("frame '" + fs + "': the model has no site '" + fs +
                       "'; it has: " + join(model_names(m, mjOBJ_SITE, m->nsite)));
    }
    impl->frames.push_back({fs, sid});
  }

  impl->reset_state();
  auto body = std::unique_ptr<MujocoBody>(new MujocoBody(std::move(impl)));
  attach_body_watch(*body);
  return body;
}

// --- joints --------------------------------------------------------------------------------------

std::vector<std::string> MujocoBody::joint_group_names() const {
  std::vector<std::string> names;
  for (const auto& g : impl_->groups) names.push_back(g.info.name);
  return names;
}

const body::JointGroupInfo& MujocoBody::joint_group(std::string_view group) const {
  return impl_->find(impl_->groups, group, "joint group").info;
}

Eigen::VectorXd MujocoBody::joint_positions(std::string_view group) const {
  const Group& g = impl_->find(impl_->groups, group, "joint group");
  Eigen::VectorXd q(g.info.size());
  for (int j = 0; j < q.size(); ++j) q[j] = impl_->d->qpos[g.qpos_adr[j]];
  return q;
}

Eigen::VectorXd MujocoBody::joint_velocities(std::string_view group) const {
  const Group& g = impl_->find(impl_->groups, group, "joint group");
  Eigen::VectorXd v(g.info.size());
  for (int j = 0; j < v.size(); ++j) v[j] = impl_->d->qvel[g.dof_adr[j]];
  return v;
}

namespace {
void check_command(const Group& g, const Eigen::VectorXd& x, const char* what) {
  ONTOGENY_CHECK(x.size() == g.info.size(), "{} for joint group '{}': expected {} values, got {}",
                 what, g.info.name, g.info.size(), x.size());
  ONTOGENY_CHECK(x.allFinite(), "{} for joint group '{}' contains a non-finite value", what,
                 g.info.name);
}
}  // namespace

void MujocoBody::command_positions(std::string_view group, const Eigen::VectorXd& q) {
  Group& g = impl_->find(impl_->groups, group, "joint group");
  check_command(g, q, "position command");
  g.setpoint = q.cwiseMax(g.ctrl_lower).cwiseMin(g.ctrl_upper);
  g.rate.setZero();
  impl_->apply_setpoints();
}

void MujocoBody::command_velocities(std::string_view group, const Eigen::VectorXd& qdot) {
  Group& g = impl_->find(impl_->groups, group, "joint group");
  check_command(g, qdot, "velocity command");
  g.rate = qdot;
}

// --- cameras -------------------------------------------------------------------------------------

std::vector<std::string> MujocoBody::camera_names() const {
  std::vector<std::string> names;
  for (const auto& c : impl_->cameras) names.push_back(c.spec.name);
  return names;
}

body::CameraIntrinsics MujocoBody::camera_intrinsics(std::string_view camera) const {
  const Camera& c = impl_->find(impl_->cameras, camera, "camera");
  body::CameraIntrinsics k;
  k.width = c.spec.width;
  k.height = c.spec.height;
  // MuJoCo's fovy is the full vertical field of view in degrees; pixels are square.
  const double fovy = impl_->m->cam_fovy[c.id] * M_PI / 180.0;
  k.fy = 0.5 * k.height / std::tan(0.5 * fovy);
  k.fx = k.fy;
  k.cx = 0.5 * k.width;
  k.cy = 0.5 * k.height;
  return k;
}

body::ImageRGB MujocoBody::capture_rgb(std::string_view camera) {
  const Camera& c = impl_->find(impl_->cameras, camera, "camera");
  body::ImageRGB image(c.spec.width, c.spec.height);
  impl_->get_renderer().render(impl_->m, impl_->d, c.id, c.spec.width, c.spec.height,
                               image.pixels.data(), nullptr);
  return image;
}

body::DepthImage MujocoBody::capture_depth(std::string_view camera) {
  body::DepthImage depth;
  capture_rgb_depth(camera, nullptr, &depth);
  return depth;
}

void MujocoBody::capture_rgb_depth(std::string_view camera, body::ImageRGB* rgb_out,
                                   body::DepthImage* depth_out) {
  const Camera& c = impl_->find(impl_->cameras, camera, "camera");
  OffscreenRenderer& r = impl_->get_renderer();
  body::ImageRGB rgb(c.spec.width, c.spec.height);
  body::DepthImage depth;
  depth.width = c.spec.width;
  depth.height = c.spec.height;
  depth.metres.resize(static_cast<std::size_t>(c.spec.width) * c.spec.height);
  r.render(impl_->m, impl_->d, c.id, c.spec.width, c.spec.height, rgb.pixels.data(),
           depth.metres.data());
  // The depth buffer holds window z in [0,1], hyperbolic in distance; invert the perspective
  // projection: z = n / (1 - b (1 - n/f)). b = 1 is the far plane: nothing there.
  const core::ProfileScope scope(core::ProfileSection::kImageConversion);
  const double n = r.znear(), f = r.zfar();
  for (float& b : depth.metres) {
    b = b >= 1.0f ? 0.0f : static_cast<float>(n / (1.0 - b * (1.0 - n / f)));
  }
  if (rgb_out) *rgb_out = std::move(rgb);
  if (depth_out) *depth_out = std::move(depth);
}

// --- touch ---------------------------------------------------------------------------------------

std::vector<std::string> MujocoBody::touch_sensor_names() const {
  std::vector<std::string> names;
  for (const auto& s : impl_->sensors) names.push_back(s.name);
  return names;
}

double MujocoBody::touch(std::string_view sensor) const {
  return impl_->d->sensordata[impl_->find(impl_->sensors, sensor, "touch sensor").adr];
}

// --- force/torque --------------------------------------------------------------------------------

std::vector<std::string> MujocoBody::force_torque_sensor_names() const {
  std::vector<std::string> names;
  for (const auto& s : impl_->force_torques) names.push_back(s.name);
  return names;
}

body::ForceTorqueReading MujocoBody::force_torque(std::string_view sensor) const {
  const ForceTorque& s = impl_->find(impl_->force_torques, sensor, "force/torque sensor");
  const mjData* d = impl_->d;
  body::ForceTorqueReading r;
  r.force = Eigen::Map<const Eigen::Vector3d>(d->sensordata + s.force_adr) +
            d->time * s.force_drift_per_s;
  r.moment = Eigen::Map<const Eigen::Vector3d>(d->sensordata + s.torque_adr) +
             d->time * s.torque_drift_per_s;
  r.R_BS =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * s.site);
  return r;
}

// --- kinematics ----------------------------------------------------------------------------------

std::vector<std::string> MujocoBody::frame_names() const {
  std::vector<std::string> names;
  for (const auto& f : impl_->frames) names.push_back(f.name);
  return names;
}

Eigen::Isometry3d MujocoBody::frame_pose(std::string_view frame) const {
  const Frame& f = impl_->find(impl_->frames, frame, "frame");
  const mjData* d = impl_->d;
  // B is the world frame: the site's world pose is X_BF as it stands.
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
  X_BF.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * f.site);
  X_BF.linear() =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * f.site);
  return X_BF;
}

Eigen::MatrixXd MujocoBody::frame_jacobian(std::string_view frame, std::string_view group) const {
  const Frame& f = impl_->find(impl_->frames, frame, "frame");
  return impl_->site_jacobian(f.site, impl_->find(impl_->groups, group, "joint group"));
}

// --- time ----------------------------------------------------------------------------------------

double MujocoBody::time() const { return impl_->d->time; }
double MujocoBody::control_period() const { return impl_->spec.control_period; }
double MujocoBody::timestep() const { return impl_->m->opt.timestep; }
std::uint64_t MujocoBody::physics_steps() const { return impl_->steps; }

void MujocoBody::advance(double seconds) {
  ONTOGENY_CHECK(seconds >= 0 && std::isfinite(seconds),
                 "advance: seconds must be finite and >= 0, got {}", seconds);
  Impl& s = *impl_;
  const double dt = s.m->opt.timestep;
  const long n = std::lround(seconds / dt);
  const core::ProfileScope scope(core::ProfileSection::kPhysics);
  // mj_step1 has already run for the current state (mj_forward at reset, the previous loop
  // otherwise), so step2 + step1 integrates and leaves positions, sites and cameras consistent
  // with qpos for the readers, at the cost of one mj_step. (Euler integrator only.)
  for (long i = 0; i < n; ++i) {
    for (auto& g : s.groups) {
      if (!g.rate.isZero(0.0)) {
        g.setpoint = (g.setpoint + g.rate * dt).cwiseMax(g.ctrl_lower).cwiseMin(g.ctrl_upper);
      }
    }
    s.apply_setpoints();
    const double t_before = s.d->time;
    if (!s.wrenches.empty()) s.apply_wrenches();
    try {
      mj_step2(s.m, s.d);
      mj_step1(s.m, s.d);
    } catch (const MujocoError& e) {
      throw body::PhysicsError(fmt::format("physics failure in step {} (body time {} s): {}",
                                           s.steps, t_before, e.what()));
    }
    ++s.steps;
    s.check_state(t_before);
    if (!s.observers.empty() && s.steps % s.steps_per_period == 0) {
      for (auto& o : s.observers) o->after_control_period(*this);
    }
  }
}

const mjModel_* MujocoBody::mj_model() const { return impl_->m; }
mjData_* MujocoBody::mj_data() const { return impl_->d; }

void MujocoBody::add_observer(std::unique_ptr<ControlObserver> observer) {
  ONTOGENY_CHECK(observer != nullptr, "add_observer: null observer");
  impl_->observers.push_back(std::move(observer));
}

void MujocoBody::reset() { impl_->reset_state(); }

// --- world access (sim/world_probe.h) ------------------------------------------------------------

void WorldProbe::set_mocap_position(std::string_view body_name, const Eigen::Vector3d& p_W) {
  const int b = body_.impl_->id(mjOBJ_BODY, body_name, "body");
  const int mocap = body_.impl_->m->body_mocapid[b];
  ONTOGENY_CHECK(mocap >= 0, "body '{}' is not a mocap body", body_name);
  ONTOGENY_CHECK(p_W.allFinite(), "set_mocap_position: non-finite position");
  for (int k = 0; k < 3; ++k) body_.impl_->d->mocap_pos[3 * mocap + k] = p_W[k];
  // Recompute positions, contacts and sensors so readers and the next step see the new pose.
  body_.impl_->forward();
}

void WorldProbe::set_mocap_pose(std::string_view body_name, const Eigen::Isometry3d& X_WB) {
  const int b = body_.impl_->id(mjOBJ_BODY, body_name, "body");
  const int mocap = body_.impl_->m->body_mocapid[b];
  ONTOGENY_CHECK(mocap >= 0, "body '{}' is not a mocap body", body_name);
  ONTOGENY_CHECK(X_WB.matrix().allFinite(), "set_mocap_pose: non-finite pose");
  const Eigen::Quaterniond q(X_WB.rotation());
  const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
  for (int k = 0; k < 3; ++k) body_.impl_->d->mocap_pos[3 * mocap + k] = X_WB.translation()[k];
  for (int k = 0; k < 4; ++k) body_.impl_->d->mocap_quat[4 * mocap + k] = wxyz[k];
  body_.impl_->forward();
}

Eigen::Vector3d WorldProbe::site_position(std::string_view site_name) const {
  const int i = body_.impl_->id(mjOBJ_SITE, site_name, "site");
  return Eigen::Map<const Eigen::Vector3d>(body_.impl_->d->site_xpos + 3 * i);
}

Eigen::Vector3d WorldProbe::body_position(std::string_view body_name) const {
  const int i = body_.impl_->id(mjOBJ_BODY, body_name, "body");
  return Eigen::Map<const Eigen::Vector3d>(body_.impl_->d->xpos + 3 * i);
}

Eigen::Vector3d WorldProbe::geom_position(std::string_view geom_name) const {
  const int i = body_.impl_->id(mjOBJ_GEOM, geom_name, "geom");
  return Eigen::Map<const Eigen::Vector3d>(body_.impl_->d->geom_xpos + 3 * i);
}

std::optional<std::string> WorldProbe::ray_geom(const Eigen::Vector3d& p_W,
                                                const Eigen::Vector3d& dir_W) const {
  const mjtNum pnt[3] = {p_W.x(), p_W.y(), p_W.z()};
  const mjtNum vec[3] = {dir_W.x(), dir_W.y(), dir_W.z()};
  int geom = -1;
  if (mj_ray(body_.impl_->m, body_.impl_->d, pnt, vec, nullptr, 1, -1, &geom) < 0 || geom < 0) {
    return std::nullopt;
  }
  const char* name = mj_id2name(body_.impl_->m, mjOBJ_GEOM, geom);
  return std::string(name ? name : "");
}

bool WorldProbe::in_contact(std::string_view geom_a, std::string_view geom_b) const {
  const int a = body_.impl_->id(mjOBJ_GEOM, geom_a, "geom");
  const int b = body_.impl_->id(mjOBJ_GEOM, geom_b, "geom");
  for (int i = 0; i < body_.impl_->d->ncon; ++i) {
    const mjContact& c = body_.impl_->d->contact[i];
    if ((c.geom1 == a && c.geom2 == b) || (c.geom1 == b && c.geom2 == a)) return true;
  }
  return false;
}

std::vector<WorldProbe::Contact> WorldProbe::contacts() const {
  const mjModel* m = body_.impl_->m;
  const mjData* d = body_.impl_->d;
  auto name = [&](mjtObj type, int id) {
    const char* n = mj_id2name(m, type, id);
    return std::string(n ? n : "");
  };
  std::vector<Contact> out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    Contact k;
    k.geom1 = name(mjOBJ_GEOM, c.geom1);
    k.geom2 = name(mjOBJ_GEOM, c.geom2);
    k.body1 = name(mjOBJ_BODY, m->geom_bodyid[c.geom1]);
    k.body2 = name(mjOBJ_BODY, m->geom_bodyid[c.geom2]);
    k.p_W = Eigen::Map<const Eigen::Vector3d>(c.pos);
    mjtNum wrench[6];
    mj_contactForce(m, d, i, wrench);
    k.normal_force = std::max(0.0, static_cast<double>(wrench[0]));
    out.push_back(std::move(k));
  }
  return out;
}

Eigen::Matrix3d WorldProbe::site_rotation(std::string_view site_name) const {
  const int i = body_.impl_->id(mjOBJ_SITE, site_name, "site");
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(body_.impl_->d->site_xmat +
                                                                        9 * i);
}

Eigen::MatrixXd WorldProbe::site_jacobian(std::string_view site_name,
                                          std::string_view group) const {
  const int i = body_.impl_->id(mjOBJ_SITE, site_name, "site");
  return body_.impl_->site_jacobian(i,
                                    body_.impl_->find(body_.impl_->groups, group, "joint group"));
}

void WorldProbe::set_joint_positions(std::string_view group, const Eigen::VectorXd& q) {
  Group& g = body_.impl_->find(body_.impl_->groups, group, "joint group");
  check_command(g, q, "joint positions");
  g.setpoint = q.cwiseMax(g.ctrl_lower).cwiseMin(g.ctrl_upper);
  g.rate.setZero();
  for (int j = 0; j < g.info.size(); ++j) {
    body_.impl_->d->qpos[g.qpos_adr[j]] = g.setpoint[j];
    body_.impl_->d->qvel[g.dof_adr[j]] = 0.0;
  }
  body_.impl_->apply_setpoints();
  body_.impl_->forward();
}

namespace {
int free_joint_of(const mjModel* m, int body, std::string_view name) {
  const int j = m->body_jntadr[body];
  ONTOGENY_CHECK(j >= 0 && m->jnt_type[j] == mjJNT_FREE, "body '{}' has no free joint", name);
  return j;
}
}  // namespace

Eigen::Isometry3d WorldProbe::free_body_pose(std::string_view body_name) const {
  const int b = body_.impl_->id(mjOBJ_BODY, body_name, "body");
  const int adr = body_.impl_->m->jnt_qposadr[free_joint_of(body_.impl_->m, b, body_name)];
  const mjtNum* q = body_.impl_->d->qpos + adr;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(q[0], q[1], q[2]);
  X.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  return X;
}

void WorldProbe::set_free_body_pose(std::string_view body_name, const Eigen::Isometry3d& X_WB) {
  const int b = body_.impl_->id(mjOBJ_BODY, body_name, "body");
  const int j = free_joint_of(body_.impl_->m, b, body_name);
  ONTOGENY_CHECK(X_WB.matrix().allFinite(), "set_free_body_pose: non-finite pose for '{}'",
                 body_name);
  mjtNum* q = body_.impl_->d->qpos + body_.impl_->m->jnt_qposadr[j];
  const Eigen::Quaterniond r(X_WB.rotation());
  const Eigen::Vector3d p = X_WB.translation();
  q[0] = p.x();
  q[1] = p.y();
  q[2] = p.z();
  q[3] = r.w();
  q[4] = r.x();
  q[5] = r.y();
  q[6] = r.z();
  for (int k = 0; k < 6; ++k) body_.impl_->d->qvel[body_.impl_->m->jnt_dofadr[j] + k] = 0.0;
  body_.impl_->forward();
}

double WorldProbe::subtree_mass(std::string_view body_name) const {
  return body_.impl_->m->body_subtreemass[body_.impl_->id(mjOBJ_BODY, body_name, "body")];
}

Eigen::Vector3d WorldProbe::subtree_com(std::string_view body_name) const {
  const int b = body_.impl_->id(mjOBJ_BODY, body_name, "body");
  return Eigen::Map<const Eigen::Vector3d>(body_.impl_->d->subtree_com + 3 * b);
}

void WorldProbe::set_body_wrench(std::string_view label, std::string_view body_name,
                                 const Eigen::Vector3d& f_W, const Eigen::Vector3d& m_W,
                                 const Eigen::Vector3d& p_B) {
  const int b = body_.impl_->id(mjOBJ_BODY, body_name, "body");
  ONTOGENY_CHECK(f_W.allFinite() && m_W.allFinite() && p_B.allFinite(),
                 "set_body_wrench '{}': non-finite force, moment or point", label);
  body_.impl_->set_wrench(Wrench{std::string(label), b, f_W, m_W, p_B});
}

void WorldProbe::set_body_spring(std::string_view label, std::string_view body_name,
                                 std::string_view anchor_body, const Eigen::Vector3d& anchor,
                                 double stiffness, double rest_length,
                                 const Eigen::Vector3d& p_B) {
  const int b = body_.impl_->id(mjOBJ_BODY, body_name, "body");
  const int a = anchor_body.empty() ? -1 : body_.impl_->id(mjOBJ_BODY, anchor_body, "body");
  ONTOGENY_CHECK(anchor.allFinite() && p_B.allFinite() && std::isfinite(stiffness) &&
                     std::isfinite(rest_length) && stiffness >= 0.0 && rest_length >= 0.0,
                 "set_body_spring '{}': non-finite or negative anchor, stiffness, rest length or "
                 "point",
                 label);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  body_.impl_->set_wrench(Wrench{std::string(label), b, zero, zero, p_B,
                                 {.anchor_body = a, .anchor = anchor, .stiffness = stiffness,
                                  .rest_length = rest_length}});
}

void WorldProbe::clear_body_wrench(std::string_view label) {
  std::erase_if(body_.impl_->wrenches, [&](const Wrench& x) { return x.label == label; });
  body_.impl_->forward();
}

std::optional<Eigen::Vector2d> WorldProbe::project_to_pixels(std::string_view camera,
                                                             const Eigen::Vector3d& p_W) const {
  const Camera& c = body_.impl_->find(body_.impl_->cameras, camera, "camera");
  const body::CameraIntrinsics k = body_.camera_intrinsics(camera);
  // cam_xmat's columns are the camera axes in world; the camera looks along its -z, y up.
  const Eigen::Vector3d p_WC =
      Eigen::Map<const Eigen::Vector3d>(body_.impl_->d->cam_xpos + 3 * c.id);
  const Eigen::Matrix3d R_WC = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
      body_.impl_->d->cam_xmat + 9 * c.id);
  const Eigen::Vector3d p_C = R_WC.transpose() * (p_W - p_WC);
  const double depth = -p_C.z();
  if (!(depth > 0)) return std::nullopt;
  return Eigen::Vector2d(k.cx + k.fx * p_C.x() / depth, k.cy - k.fy * p_C.y() / depth);
}

std::vector<std::string> WorldProbe::model_joint_names() const {
  return model_names(body_.impl_->m, mjOBJ_JOINT, body_.impl_->m->njnt);
}

}  // namespace ontogeny::sim
