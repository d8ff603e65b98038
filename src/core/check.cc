#include "core/check.h"

#include <filesystem>

namespace ontogeny::core {

void check_failed(const char* condition, const char* file, int line, const std::string& message) {
  const std::string where = std::filesystem::path(file).filename().string();
  throw InternalError(fmt::format("internal error at {}:{}: {}{}{}", where, line, condition,
                                  message.empty() ? "" : ": ", message));
}

}  // namespace ontogeny::core
