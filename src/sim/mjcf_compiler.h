#pragma once
// Compiling MJCF text with MuJoCo, for the sim module's loaders (models and object files).

#include <string>

struct mjModel_;

namespace ontogeny::sim {

// Compiles MJCF text from memory through MuJoCo's virtual file system, `virtual_name` being the
// name MuJoCo's messages give it. Returns nullptr with `error` set on failure; every MuJoCo error
// on the way (an empty text, a failed compile) lands in `error`, never in a prompt. A failed
// allocation throws OutOfMemory.
mjModel_* compile_mjcf(const std::string& text, const char* virtual_name, std::string* error);

}  // namespace ontogeny::sim
