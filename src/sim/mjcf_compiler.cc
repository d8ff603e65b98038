#include "sim/mjcf_compiler.h"

#include <mujoco/mujoco.h>

#include <climits>
#include <cstring>
#include <memory>

#include "sim/errors.h"

namespace ontogeny::sim {

mjModel* compile_mjcf(const std::string& text, const char* virtual_name, std::string* error) {
  install_mujoco_handlers();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    *error = "the file is empty";
    return nullptr;
  }
  if (text.size() > INT_MAX / 2) {
    *error = "the file is too large for MuJoCo";
    return nullptr;
  }
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: keep it off the stack
  mj_defaultVFS(vfs.get());
  mjModel* m = nullptr;
  try {
    if (mj_makeEmptyFileVFS(vfs.get(), virtual_name, static_cast<int>(text.size())) != 0) {
      *error = "cannot make a virtual file";
    } else {
      std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), virtual_name)], text.data(),
                  text.size());
      char buf[1024] = "";
      m = mj_loadXML(virtual_name, vfs.get(), buf, sizeof(buf));
      *error = buf;
    }
  } catch (const MujocoError& e) {
    *error = e.what();
    m = nullptr;
  }
  mj_deleteVFS(vfs.get());
  return m;
}

}  // namespace ontogeny::sim
