#include "sim/object_file.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>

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

// Compiles MJCF text through MuJoCo's virtual file system; nullptr and `error` on failure.
mjModel* compile(const std::string& text, std::string* error) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "ontogeny_object.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())) != 0) {
    *error = "cannot make a virtual file";
    return nullptr;
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], text.data(), text.size());
  char buf[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), buf, sizeof(buf));
  mj_deleteVFS(vfs.get());
  *error = buf;
  return m;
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

}  // namespace

ObjectModel load_object_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw object_error(file, "cannot be read");
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();

  // MuJoCo's own verdict first: its message names the line.
  std::string error;
  mjModel* m = compile(text, &error);
  if (!m) throw object_error(file, "MuJoCo rejects it: ", error);
  std::unique_ptr<mjModel, void (*)(mjModel*)> model(m, mj_deleteModel);

  ObjectModel out;
  out.name = file.stem().string();
  out.file = file;

  // Structure: one body under the world, named like the file, no joints, some mass.
  std::vector<int> top;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_parentid[b] == 0) top.push_back(b);
  }
  if (top.size() != 1) {
    throw object_error(file, "its <worldbody> must hold exactly one <body>, found ", top.size());
  }
  const char* body_name = mj_id2name(m, mjOBJ_BODY, top[0]);
  const std::string found = body_name ? body_name : "";
  if (found != out.name) {
    throw object_error(file, "its body is named '", found, "' but must be named like the file, '",
                       out.name, "'");
  }
  if (m->njnt != 0) {
    throw object_error(file, "it has ", m->njnt,
                       " joint(s); an object has none (the loader adds the free joint)");
  }
  if (!(m->body_subtreemass[top[0]] > 0)) throw object_error(file, "it has no mass (no geoms?)");
  if (m->ngeom == 0) throw object_error(file, "it has no geoms");
  for (int g = 0; g < m->ngeom; ++g) {
    const char* gn = mj_id2name(m, mjOBJ_GEOM, g);
    if (!gn || !*gn) {
      throw object_error(file, "geom ", g, " has no name (every geom is named, for scoring)");
    }
    out.geoms.push_back(out.name + "/" + gn);
    if (std::strncmp(gn, "handle", 6) == 0) out.handle_geoms.push_back(out.name + "/" + gn);
  }

  // Only <worldbody> (and <compiler> / <option>-free files) are supported.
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

  // The body text: from the first <body to the end of the worldbody.
  const std::size_t wb = text.find("<worldbody");
  const std::size_t wb_open_end = text.find('>', wb);
  const std::size_t wb_close = text.find("</worldbody>", wb_open_end);
  std::string inner = text.substr(wb_open_end + 1, wb_close - wb_open_end - 1);
  const std::size_t body_open = inner.find("<body");
  const std::size_t body_tag_end = inner.find('>', body_open);
  std::string tag = inner.substr(body_open, body_tag_end - body_open + 1);
  std::string rest = inner.substr(body_tag_end + 1);
  const std::size_t last_close = rest.rfind("</body>");
  rest = rest.substr(0, last_close + 7);
  // The top body's pose is the platform's to set.
  static const std::regex pose(R"(\s(pos|quat|euler|axisangle|xyaxes|zaxis)\s*=\s*"[^"]*")");
  tag = std::regex_replace(tag, pose, "");
  if (tag.find("childclass") == std::string::npos) {
    tag.insert(5, " childclass=\"object\"");
  }
  // Nested names get the object's prefix.
  static const std::regex nested_name(R"((\sname\s*=\s*")([^"]*)("))");
  rest = std::regex_replace(rest, nested_name, "$1" + out.name + "/$2$3");
  out.body_xml = tag + rest;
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
