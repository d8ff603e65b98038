#include "sim/object_file.h"

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>

#include "sim/mjcf_compiler.h"
#include "sim/model_template.h"

namespace ontogeny::sim {

namespace {

// Message text built with a stream (GCC 12's false -Wrestrict on string operator+ chains).
template <class... Parts>
ModelError object_error(const std::filesystem::path& file, const Parts&... parts) {
  std::ostringstream msg;
  msg << "object file '" << file.string() << "': ";
  (msg << ... << parts);
  return ModelError(msg.str());
}

// Top-level element names of `text` inside the root element (comments and <?...?> skipped).
std::vector<std::string> top_level_elements(const std::string& text, std::size_t begin,
                                            std::size_t end) {
  std::vector<std::string> names;
  int depth = 0;
  std::size_t pos = begin;
  while (pos < end) {
    const std::size_t open = text.find('<', pos);
    if (open == std::string::npos || open >= end) break;
    if (text.compare(open, 4, "<!--") == 0) {
      const std::size_t close = text.find("-->", open);
      pos = close == std::string::npos ? end : close + 3;
      continue;
    }
    const std::size_t close = text.find('>', open);
    if (close == std::string::npos) break;
    const bool closing = text[open + 1] == '/';
    const bool self_closing = text[close - 1] == '/';
    if (text[open + 1] == '?' || text[open + 1] == '!') {
      pos = close + 1;
      continue;
    }
    if (closing) {
      --depth;
    } else {
      std::size_t n = open + 1;
      while (n < close && !std::isspace(static_cast<unsigned char>(text[n])) && text[n] != '/') ++n;
      if (depth == 0) names.push_back(text.substr(open + 1, n - open - 1));
      if (!self_closing) ++depth;
    }
    pos = close + 1;
  }
  return names;
}

// The file's text; refuses what is not a readable regular file of a plausible size.
std::string read_object_text(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw object_error(file, "cannot be read: no such file");
  if (!std::filesystem::is_regular_file(file, ec)) throw object_error(file, "is not a regular file");
  if (std::filesystem::file_size(file, ec) > kMaxObjectFileBytes) {
    throw object_error(file, "is larger than ", kMaxObjectFileBytes, " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw object_error(file, "cannot be read");
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

// One body under the world, named like the file, no joints: the top body's id.
int check_structure(const mjModel* m, const std::filesystem::path& file, const std::string& name) {
  std::vector<int> top;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_parentid[b] == 0) top.push_back(b);
  }
  if (top.size() != 1) {
    throw object_error(file, "its <worldbody> must hold exactly one <body>, found ", top.size());
  }
  const char* body_name = mj_id2name(m, mjOBJ_BODY, top[0]);
  const std::string found = body_name ? body_name : "";
  if (found != name) {
    throw object_error(file, "its body is named '", found, "' but must be named like the file, '",
                       name, "'");
  }
  if (m->njnt != 0) {
    throw object_error(file, "it has ", m->njnt,
                       " joint(s); an object has none (the loader adds the free joint)");
  }
  if (m->ngeom == 0) throw object_error(file, "it has no geoms");
  return top[0];
}

bool all_finite(const mjtNum* values, int n) {
  return std::all_of(values, values + n, [](mjtNum v) { return std::isfinite(v); });
}

// Half-extents along the axes of frame `R_FW` of geom `g`'s bounding box; empty for a type an
// object may not use (a plane is infinite, meshes and height fields need assets).
std::optional<Eigen::Vector3d> geom_half_extent(const mjModel* m, const mjData* d, int g,
                                                const Eigen::Matrix3d& R_FW) {
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WG(d->geom_xmat + 9 * g);
  const Eigen::Matrix3d R = R_FW * R_WG;  // geom axes in frame F
  const Eigen::Map<const Eigen::Vector3d> size(m->geom_size + 3 * g);
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      return Eigen::Vector3d::Constant(size[0]);
    case mjGEOM_CAPSULE:
      return (R.col(2).cwiseAbs() * size[1]).array() + size[0];
    case mjGEOM_CYLINDER: {
      const Eigen::Array3d radial = (1.0 - R.col(2).array().square()).max(0.0).sqrt();
      return (R.col(2).cwiseAbs() * size[1]).array() + radial * size[0];
    }
    case mjGEOM_BOX:
      return R.cwiseAbs() * size;
    case mjGEOM_ELLIPSOID:
      return (R * size.asDiagonal()).rowwise().norm();
    default:
      return std::nullopt;
  }
}

// Finite numbers, a plausible size and mass, nothing below the base plane (the body frame is the
// base's centre), and a geom the range camera can see: checked here, so that a bad file is named
// now and not misdescribed later ("outside the camera's view").
void check_geometry(const mjModel* m, const std::filesystem::path& file, int top,
                    ObjectModel& out) {
  if (!all_finite(m->geom_size, 3 * m->ngeom) || !all_finite(m->geom_pos, 3 * m->ngeom) ||
      !all_finite(m->geom_quat, 4 * m->ngeom) || !all_finite(m->body_pos, 3 * m->nbody) ||
      !all_finite(m->body_quat, 4 * m->nbody) || !all_finite(m->body_mass, m->nbody)) {
    throw object_error(file, "it holds a number that is not finite (NaN or infinity)");
  }
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(m), mj_deleteData);
  mjData* d = data.get();
  mj_kinematics(m, d);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * top);
  const Eigen::Map<const Eigen::Vector3d> p_WB(d->xpos + 3 * top);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  Eigen::Vector3d handle_lo = lo, handle_hi = hi;
  bool visible = false;
  for (int g = 0; g < m->ngeom; ++g) {
    const auto half = geom_half_extent(m, d, g, R_WB.transpose());
    if (!half) {
      throw object_error(file, "geom '", mj_id2name(m, mjOBJ_GEOM, g),
                         "' has a type an object cannot use (sphere, capsule, cylinder, box or "
                         "ellipsoid)");
    }
    const Eigen::Vector3d centre =
        R_WB.transpose() * (Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g) - p_WB);
    lo = lo.cwiseMin(centre - *half);
    hi = hi.cwiseMax(centre + *half);
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name && std::strncmp(name, "handle", 6) == 0) {
      handle_lo = handle_lo.cwiseMin(centre - *half);
      handle_hi = handle_hi.cwiseMax(centre + *half);
    }
    // The renderer draws geom groups 0-2 (mjv_defaultOption); alpha 0 draws nothing.
    visible |= m->geom_group[g] >= 0 && m->geom_group[g] <= 2 && m->geom_rgba[4 * g + 3] > 0;
  }
  const double mass = m->body_subtreemass[top];
  if (!(mass >= kMinObjectMass && mass <= kMaxObjectMass)) {
    throw object_error(file, "its mass ", mass, " kg is not plausible for an object to grasp (",
                       kMinObjectMass, " to ", kMaxObjectMass, " kg)");
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent >= kMinObjectSize && extent <= kMaxObjectSize)) {
    throw object_error(file, "it is ", extent, " m across, not a plausible object to grasp (",
                       kMinObjectSize, " to ", kMaxObjectSize, " m)");
  }
  if (lo.z() < -kBasePlaneTolerance) {
    throw object_error(file, "its geometry reaches ", -lo.z(),
                       " m below its base plane; the body frame must sit at the centre of the "
                       "object's base (z = 0 is the table top)");
  }
  if (!visible) {
    throw object_error(file, "no geom can be seen by the camera (all transparent, or all in geom "
                             "groups 3-5)");
  }
  out.bounds_lo = lo;
  out.bounds_hi = hi;
  const bool handle = handle_lo.allFinite();
  out.handle_lo = handle ? handle_lo : lo;
  out.handle_hi = handle ? handle_hi : hi;
}

// The geoms' model names (prefixed "NAME/"), and those that mark the handle.
void collect_geoms(const mjModel* m, const std::filesystem::path& file, ObjectModel& out) {
  for (int g = 0; g < m->ngeom; ++g) {
    const char* gn = mj_id2name(m, mjOBJ_GEOM, g);
    if (!gn || !*gn) {
      throw object_error(file, "geom ", g, " has no name (every geom is named, for scoring)");
    }
    out.geoms.push_back(out.name + "/" + gn);
    if (std::strncmp(gn, "handle", 6) == 0) out.handle_geoms.push_back(out.name + "/" + gn);
  }
}

// Only <worldbody> is supported at the top level (no <asset>, <default>, <compiler>, ...).
void check_top_level_elements(const std::string& text, const std::filesystem::path& file) {
  const std::size_t root = text.find("<mujoco");
  const std::size_t root_open_end = text.find('>', root);
  const std::size_t root_close = text.rfind("</mujoco>");
  if (root == std::string::npos || root_open_end == std::string::npos ||
      root_close == std::string::npos) {
    throw object_error(file, "expected a <mujoco> root element with a closing </mujoco>");
  }
  for (const std::string& element : top_level_elements(text, root_open_end + 1, root_close)) {
    if (element != "worldbody") {
      throw object_error(file, "<", element,
                         "> is not supported in an object file; only <worldbody> is");
    }
  }
}

// `text` without its <!-- --> comments (an unclosed one runs to the end).
std::string without_comments(std::string text) {
  for (std::size_t at = text.find("<!--"); at != std::string::npos; at = text.find("<!--", at)) {
    const std::size_t end = text.find("-->", at + 4);
    text.erase(at, end == std::string::npos ? std::string::npos : end + 3 - at);
  }
  return text;
}

// The <body> element as it goes into a platform (see ObjectModel::body_xml); nullopt if the text
// does not hold it plainly (a self-closing worldbody or body, CDATA) for the splice.
std::optional<std::string> platform_body_xml(const std::string& file_text,
                                             const std::string& name) {
  // The body text: from the first <body to the end of the worldbody.
  const std::string text = without_comments(file_text);
  const std::size_t wb = text.find("<worldbody");
  const std::size_t wb_open_end = text.find('>', wb);
  const std::size_t wb_close = text.find("</worldbody>", wb_open_end);
  if (wb == std::string::npos || wb_open_end == std::string::npos ||
      wb_close == std::string::npos) {
    return std::nullopt;
  }
  std::string inner = text.substr(wb_open_end + 1, wb_close - wb_open_end - 1);
  const std::size_t body_open = inner.find("<body");
  const std::size_t body_tag_end = inner.find('>', body_open);
  if (body_open == std::string::npos || body_tag_end == std::string::npos ||
      inner[body_tag_end - 1] == '/' || inner.find("<![CDATA[") != std::string::npos) {
    return std::nullopt;
  }
  std::string tag = inner.substr(body_open, body_tag_end - body_open + 1);
  std::string rest = inner.substr(body_tag_end + 1);
  const std::size_t last_close = rest.rfind("</body>");
  if (last_close == std::string::npos) return std::nullopt;
  rest = rest.substr(0, last_close + 7);
  // The top body's pose is the platform's to set.
  static const std::regex pose(R"(\s(pos|quat|euler|axisangle|xyaxes|zaxis)\s*=\s*"[^"]*")");
  tag = std::regex_replace(tag, pose, "");
  if (tag.find("childclass") == std::string::npos) {
    tag.insert(5, " childclass=\"object\"");
  }
  // Nested names get the object's prefix.
  static const std::regex nested_name(R"((\sname\s*=\s*")([^"]*)("))");
  rest = std::regex_replace(rest, nested_name, "$1" + name + "/$2$3");
  return tag + rest;
}

}  // namespace


ObjectModel load_object_file(const std::filesystem::path& file) {
  return parse_object_file(read_object_text(file), file);
}

ObjectModel parse_object_file(const std::string& text, const std::filesystem::path& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw object_error(file, "is empty");
  // MuJoCo's own verdict first: its message names the line.
  std::string error;
  mjModel* m = compile_mjcf(text, "ontogeny_object.xml", &error);
  if (!m) throw object_error(file, "MuJoCo rejects it: ", error);
  std::unique_ptr<mjModel, void (*)(mjModel*)> model(m, mj_deleteModel);
  check_top_level_elements(text, file);

  ObjectModel out;
  out.name = file.stem().string();
  out.file = file;
  const int top = check_structure(m, file, out.name);
  check_geometry(m, file, top, out);
  collect_geoms(m, file, out);
  const std::optional<std::string> body = platform_body_xml(text, out.name);
  if (!body) {
    throw object_error(file, "its <body> cannot be spliced into a platform: write it plainly as "
                             "<body ...> ... </body> inside <worldbody> ... </worldbody>");
  }
  out.body_xml = *body;
  return out;
}

std::vector<std::filesystem::path> list_object_files(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw ModelError("object directory '" + dir.string() + "' is not a readable directory");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".xml") {
      files.push_back(entry.path());
    }
  }
  if (ec) {
    throw ModelError("object directory '" + dir.string() + "' cannot be listed: " + ec.message());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path objects_dir() { return models_dir() / "objects"; }

}  // namespace ontogeny::sim
