#include "core/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace ontogeny::core {

Progress::Progress(std::string label, int total)
    : Progress(std::move(label), total, ::isatty(STDERR_FILENO) == 1) {}

Progress::Progress(std::string label, int total, bool enabled)
    : label_(std::move(label)), total_(total > 0 ? total : 1), enabled_(enabled) {}

Progress::~Progress() {
  if (enabled_ && !finished_) std::fputs("\n", stderr);
}

void Progress::update(int done, const std::string& note) {
  if (!enabled_) return;
  // Redraw at most ~20 times a second: terminals are slow.
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(50)) return;
  last_draw_ = now;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(static_cast<double>(done) / total_ * kWidth);
  const std::string bar =
      std::string(static_cast<std::size_t>(std::min(filled, kWidth)), '#') +
      std::string(static_cast<std::size_t>(kWidth - std::min(filled, kWidth)), '.');
  std::fputs(fmt::format("\r{} [{}] {}/{} {}\x1b[K", label_, bar, done, total_, note).c_str(),
             stderr);
  std::fflush(stderr);
}

void Progress::finish(const std::string& note) {
  if (!enabled_ || finished_) return;
  last_draw_ = {};
  update(total_, note);
  std::fputs("\n", stderr);
  finished_ = true;
}

}  // namespace ontogeny::core
