#pragma once
// A generator's full state as text, for checkpoints: the standard's operator<< and operator>> of
// std::mt19937_64 write and read back the engine exactly, so a resumed run draws what an
// uninterrupted one would.

#include <random>
#include <string>

namespace ontogeny::core {

std::string rng_state(const std::mt19937_64& rng);
// Sets `rng` to the state `state` describes; a malformed string is a failed check
// (core::InternalError) and leaves `rng` unchanged.
void restore_rng(std::mt19937_64& rng, const std::string& state);

}  // namespace ontogeny::core
