#include "core/video_encoder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace ontogeny::core {
namespace {

std::string ffmpeg_program() {
  const char* env = std::getenv("ONTOGENY_FFMPEG");
  return env && *env ? env : "ffmpeg";
}

// Runs `argv` with stdin from `stdin_fd` (-1: /dev/null) and stdout + stderr into `log`; its pid.
pid_t spawn(const std::vector<std::string>& argv, int stdin_fd, const std::filesystem::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdin_fd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, stdin_fd, 0);
  } else {
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  }
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // Its own process group: Ctrl-C stops the run, which then ends the video itself.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], &actions, &attr, args.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// The exit status of `pid` as text: "" for exit code 0.
std::string wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  return WIFEXITED(status) ? fmt::format("exit code {}", WEXITSTATUS(status))
                           : fmt::format("signal {}", WTERMSIG(status));
}

std::filesystem::path temp_log() {
  std::string name = (std::filesystem::temp_directory_path() / "ontogeny-ffmpeg-XXXXXX").string();
  const int fd = mkstemp(name.data());
  if (fd >= 0) close(fd);
  return name;
}

// The last `lines` lines of a file, joined by "; ".
std::string tail_of(const std::filesystem::path& file, int lines) {
  std::ifstream in(file);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) all.push_back(line);
  }
  std::string out;
  for (std::size_t i = all.size() > std::size_t(lines) ? all.size() - lines : 0; i < all.size();
       ++i) {
    out += (out.empty() ? "" : "; ") + all[i];
  }
  return out;
}

}  // namespace

std::optional<std::string> video_unavailable() {
  const std::string program = ffmpeg_program();
  const std::filesystem::path log = temp_log();
  const pid_t pid = spawn({program, "-hide_banner", "-encoders"}, -1, log);
  const std::string status = pid < 0 ? "cannot be started" : wait_for(pid);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(log);
  if (pid < 0) {
    return fmt::format("'{}' not found; install Debian's ffmpeg (scripts/setup does)", program);
  }
  if (!status.empty()) return fmt::format("'{} -encoders' failed ({})", program, status);
  if (text.find("libx264") == std::string::npos) {
    return fmt::format("'{}' has no libx264 (H.264) encoder", program);
  }
  return std::nullopt;
}

VideoEncoder::VideoEncoder(const std::filesystem::path& file, int width, int height, double fps)
    : width_(width), height_(height), log_(temp_log()) {
  if (width % 2 || height % 2) {
    throw std::invalid_argument(fmt::format("video size {}x{} is not even", width, height));
  }
  // A write to a pipe whose reader has gone must be an error to report, not a fatal signal.
  signal(SIGPIPE, SIG_IGN);
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("video: cannot make a pipe to ffmpeg");
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  // veryfast and CRF 28: a software-rendered scene compresses well; the size is docs' table.
  const std::vector<std::string> argv = {ffmpeg_program(),
                                         "-hide_banner",
                                         "-loglevel",
                                         "error",
                                         "-y",
                                         "-f",
                                         "rawvideo",
                                         "-pix_fmt",
                                         "rgb24",
                                         "-s",
                                         fmt::format("{}x{}", width, height),
                                         "-r",
                                         fmt::format("{}", fps),
                                         "-i",
                                         "-",
                                         "-c:v",
                                         "libx264",
                                         "-preset",
                                         "veryfast",
                                         "-crf",
                                         "28",
                                         "-pix_fmt",
                                         "yuv420p",
                                         "-movflags",
                                         "+faststart",
                                         file.string()};
  pid_ = spawn(argv, fds[0], log_);
  close(fds[0]);
  if (pid_ < 0) {
    close(fds[1]);
    std::filesystem::remove(log_);
    throw std::runtime_error(fmt::format("video: cannot start '{}'", argv[0]));
  }
  pipe_fd_ = fds[1];
}

VideoEncoder::~VideoEncoder() {
  if (pipe_fd_ >= 0 || pid_ >= 0) finish();
  std::error_code ec;
  std::filesystem::remove(log_, ec);
}

bool VideoEncoder::write_frame(const std::uint8_t* rgb) {
  if (pipe_fd_ < 0) return false;
  const std::size_t size = static_cast<std::size_t>(width_) * height_ * 3;
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = write(pipe_fd_, rgb + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = fmt::format("ffmpeg stopped reading frames ({})", std::strerror(errno));
      close(pipe_fd_);
      pipe_fd_ = -1;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  ++frames_;
  return true;
}

std::string VideoEncoder::finish() {
  if (pipe_fd_ >= 0) close(pipe_fd_);
  pipe_fd_ = -1;
  if (pid_ >= 0) {
    const std::string status = wait_for(pid_);
    pid_ = -1;
    if (!status.empty()) {
      const std::string said = tail_of(log_, 3);
      error_ = fmt::format("ffmpeg failed ({}){}{}", status, said.empty() ? "" : ": ", said);
    }
  }
  return error_;
}

}  // namespace ontogeny::core
