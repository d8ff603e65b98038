#pragma once
// Always-on checks for programmer bugs (Drake's DRAKE_DEMAND): a broken invariant or a misused
// API, never bad user input. Bad input is core::ConfigError (or another error that names the
// input); expected outcomes are values. A failed check throws core::InternalError, which the
// program reports as a bug (exit code 1), with the condition, file and line.
//
//   ONTOGENY_CHECK(q.size() == group.size(), "joint group '{}': expected {} values, got {}",
//                  name, group.size(), q.size());

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace ontogeny::core {

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void check_failed(const char* condition, const char* file, int line,
                               const std::string& message);

}  // namespace ontogeny::core

// Checks `condition` in every build type; the message (fmt format string and arguments, or none)
// says what was expected and what was found.
#define ONTOGENY_CHECK(condition, ...)                                                     \
  do {                                                                                     \
    if (!(condition)) {                                                                    \
      ::ontogeny::core::check_failed(#condition, __FILE__, __LINE__,                       \
                                     ::ontogeny::core::detail::check_message(__VA_ARGS__)); \
    }                                                                                      \
  } while (false)

namespace ontogeny::core::detail {
inline std::string check_message() { return {}; }
template <class... Args>
std::string check_message(fmt::format_string<Args...> format, Args&&... args) {
  return fmt::format(format, std::forward<Args>(args)...);
}
}  // namespace ontogeny::core::detail
