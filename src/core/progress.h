#pragma once
// A one-line progress bar on a terminal; silent when stderr is not a terminal (piped, CI).

#include <chrono>
#include <string>

namespace ontogeny::core {

class Progress {
 public:
  // `enabled` defaults to "stderr is a terminal".
  Progress(std::string label, int total);
  Progress(std::string label, int total, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(int done, const std::string& note = "");
  void finish(const std::string& note = "");
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  int total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace ontogeny::core
