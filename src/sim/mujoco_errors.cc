#include <mujoco/mujoco.h>

#include <cstring>
#include <mutex>
#include <new>
#include <string>

#include "sim/errors.h"

namespace ontogeny::sim {
namespace {

thread_local std::string g_last_warning;

// MuJoCo's default warning handler prints and appends to MUJOCO_LOG.TXT in the working directory;
// the body detects warnings through mjData::warning and reports them as PhysicsError, so this only
// keeps the text for that message.
void keep_warning(const char* msg) { g_last_warning = msg ? msg : ""; }

// MuJoCo's default error handler prints "Press Enter to exit", waits on stdin and exits; we throw
// instead, so the caller can name the file or the step. MuJoCo's C code is built with unwind
// tables, so the exception passes through it (leaking what that call had allocated, once, on a
// path that ends the run). A failed allocation is an out-of-memory, and is thrown as one.
[[noreturn]] void throw_error(const char* msg) {
  const std::string text = msg ? msg : "unknown error";
  if (text.find("allocate") != std::string::npos) throw OutOfMemory("MuJoCo: " + text);
  throw MujocoError(text);
}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_error;
    mju_user_warning = keep_warning;
  });
}

const std::string& last_mujoco_warning() { return g_last_warning; }

}  // namespace ontogeny::sim
