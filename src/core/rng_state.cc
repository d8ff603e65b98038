#include "core/rng_state.h"

#include <sstream>

#include "core/check.h"

namespace ontogeny::core {

std::string rng_state(const std::mt19937_64& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

void restore_rng(std::mt19937_64& rng, const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 read;
  in >> read;
  const bool read_ok = !in.fail();
  // Anything but whitespace after it means the string was not one engine's state.
  char extra = 0;
  const bool trailing = read_ok && static_cast<bool>(in >> extra);
  ONTOGENY_CHECK(read_ok && !trailing, "restore_rng: not a std::mt19937_64 state ({} chars)",
                 state.size());
  rng = read;
}

}  // namespace ontogeny::core
