#pragma once
// Errors raised by the MuJoCo implementation of Body (physics errors are body::PhysicsError).

#include <new>
#include <stdexcept>
#include <string>

namespace ontogeny::sim {

// A model that cannot be used: MJCF that MuJoCo rejects, a template placeholder without a value,
// a joint, camera or sensor the BodySpec names but the model lacks. The message names the thing.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An error MuJoCo raised through mju_error (a bad argument, an impossible buffer). Loaders turn it
// into a ModelError naming the file, stepping into a body::PhysicsError; elsewhere its message
// starts with "MuJoCo: ".
class MujocoError : public std::runtime_error {
 public:
  explicit MujocoError(const std::string& what) : std::runtime_error("MuJoCo: " + what) {}
};

// An allocation that failed inside MuJoCo: a std::bad_alloc with MuJoCo's message.
class OutOfMemory : public std::bad_alloc {
 public:
  explicit OutOfMemory(std::string what) : what_(std::move(what)) {}
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  std::string what_;
};

// Installs MuJoCo's user error and warning handlers, once per process (thread-safe): an error
// throws MujocoError (OutOfMemory for a failed allocation) instead of prompting "Press Enter to
// exit" and exiting; a warning is kept for last_mujoco_warning() instead of being printed and
// logged to MUJOCO_LOG.TXT in the user's folder. `ontogeny` calls it at start-up; every loader
// calls it too, so that a library user gets the same behaviour.
void install_mujoco_handlers();
const std::string& last_mujoco_warning();

}  // namespace ontogeny::sim
