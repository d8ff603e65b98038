#pragma once
// Errors raised by the MuJoCo implementation of Body (physics errors are body::PhysicsError).

#include <stdexcept>

namespace ontogeny::sim {

// A model that cannot be used: MJCF that MuJoCo rejects, a template placeholder without a value,
// a joint, camera or sensor the BodySpec names but the model lacks. The message names the thing.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ontogeny::sim
