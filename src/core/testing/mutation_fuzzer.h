#pragma once
// A seeded mutation fuzzer for the tests: random edits of valid seed inputs (byte flips, inserts,
// deletions, repeated chunks, and tokens that break parsers: brackets, quotes, huge and odd
// numbers, XML tags). Deterministic for a seed, so a failure reproduces from its index.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace ontogeny::core::testing {

class MutationFuzzer {
 public:
  MutationFuzzer(std::vector<std::string> seeds, std::vector<std::string> tokens,
                 std::uint64_t seed)
      : seeds_(std::move(seeds)), tokens_(std::move(tokens)), rng_(seed) {}

  // The next input: a seed with 1-8 random edits.
  std::string next() {
    std::string s = seeds_[pick(seeds_.size())];
    const int edits = 1 + static_cast<int>(pick(8));
    for (int e = 0; e < edits; ++e) edit(s);
    return s;
  }

 private:
  std::size_t pick(std::size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }
  void edit(std::string& s) {
    const std::size_t at = pick(s.size() + 1);
    switch (pick(6)) {
      case 0:  // flip a byte's bits
        if (!s.empty()) s[std::min(at, s.size() - 1)] ^= static_cast<char>(1 + pick(255));
        break;
      case 1:  // insert a random byte
        s.insert(at, 1, static_cast<char>(pick(256)));
        break;
      case 2:  // delete a run
        s.erase(at, 1 + pick(16));
        break;
      case 3: {  // repeat a chunk, up to a few hundred times (deep nesting, long names)
        const std::size_t len = 1 + pick(8);
        const std::string chunk = s.substr(at, len);
        std::string repeated;
        for (std::size_t k = 0, n = 1 + pick(300); k < n; ++k) repeated += chunk;
        s.insert(at, repeated);
        break;
      }
      default:  // insert or overwrite with a token
        if (!tokens_.empty()) s.insert(at, tokens_[pick(tokens_.size())]);
        break;
    }
  }

  std::vector<std::string> seeds_;
  std::vector<std::string> tokens_;
  std::mt19937_64 rng_;
};

// How many inputs a fuzz test runs: ONTOGENY_FUZZ_INPUTS if set (the documented long run sets
// 1000000), else `default_count` (CI's).
inline long fuzz_inputs(long default_count) {
  const char* env = std::getenv("ONTOGENY_FUZZ_INPUTS");
  return env ? std::max(1L, std::atol(env)) : default_count;
}

}  // namespace ontogeny::core::testing
