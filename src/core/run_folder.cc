#include "core/run_folder.h"

#include <fmt/format.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/check.h"

namespace ontogeny::core {

RunFolder RunFolder::open(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path)) {
    throw RunFolderError(fmt::format("cannot create output folder '{}': {}", path.string(),
                                     ec ? ec.message() : "not a directory"));
  }
  const auto probe = path / ".ontogeny-write-probe";
  {
    std::ofstream out(probe);
    if (!out || !(out << "probe") || !out.flush()) {
      throw RunFolderError(fmt::format("output folder '{}' is not writable", path.string()));
    }
  }
  std::filesystem::remove(probe, ec);
  return RunFolder(path, lock(path));
}

struct RunFolder::Lock {
  int fd = -1;
  ~Lock() {
    if (fd >= 0) ::close(fd);  // releases the flock
  }
};

// The folder's lock, or a RunFolderError naming the process that holds it.
std::shared_ptr<const RunFolder::Lock> RunFolder::lock(const std::filesystem::path& path) {
  const auto file = path / ".ontogeny.lock";
  auto held = std::make_shared<Lock>();
  held->fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (held->fd < 0) {
    throw RunFolderError(fmt::format("cannot lock output folder '{}': {}", path.string(),
                                     std::error_code(errno, std::generic_category()).message()));
  }
  if (::flock(held->fd, LOCK_EX | LOCK_NB) != 0) {
    std::ifstream in(file);
    std::string holder;
    std::getline(in, holder);
    throw RunFolderError(fmt::format(
        "output folder '{}' is in use by another run (process {}); choose another --out",
        path.string(), holder.empty() ? "unknown" : holder));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  // The holder's process id, for the message of a refused run; the lock holds without it.
  if (::ftruncate(held->fd, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::write(held->fd, pid.data(), pid.size());
  }
  return held;
}

namespace {

// The temporary file of the write in progress, for remove_unfinished_write(): a fixed buffer and
// an atomic flag, which a signal handler may read. Writes come from one thread (the runner's).
char g_unfinished[4096];
std::atomic<bool> g_unfinished_set{false};

struct UnfinishedWrite {
  explicit UnfinishedWrite(const std::string& tmp) {
    if (tmp.size() >= sizeof(g_unfinished)) return;  // no path that long on Linux anyway
    std::memcpy(g_unfinished, tmp.c_str(), tmp.size() + 1);
    g_unfinished_set = true;
  }
  ~UnfinishedWrite() { g_unfinished_set = false; }
};

}  // namespace

void remove_unfinished_write() noexcept {
  if (g_unfinished_set) ::unlink(g_unfinished);
}

void write_file_atomically(const std::filesystem::path& file, const std::string& content) {
  // A temporary name unique to this process and call, beside the target so that the rename stays
  // on one file system and is atomic.
  static std::atomic<unsigned> counter{0};
  const auto tmp = file.string() + ".tmp" + std::to_string(::getpid()) + "-" +
                   std::to_string(counter++);
  const UnfinishedWrite unfinished(tmp);
  // Whatever fails, the temporary file goes and the message says which file and why.
  const auto fail = [&](const std::string& why) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw RunFolderError(fmt::format("cannot write '{}': {}", file.string(), why));
  };
  const auto reason = [] {
    return errno != 0 ? std::error_code(errno, std::generic_category()).message()
                      : std::string("the write failed");
  };
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(reason());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();  // flushes: a full disk shows here at the latest
    if (!out) fail(reason());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) fail(ec.message());
}

void RunFolder::write_text(const std::string& name, const std::string& content) const {
  write_file_atomically(file(name), content);
}

void RunFolder::remove_stale(const std::vector<std::string>& names) const {
  for (const std::string& name : names) {
    std::error_code ec;
    std::filesystem::remove(file(name), ec);
    if (ec)
      throw RunFolderError(
          fmt::format("cannot remove old '{}': {}", file(name).string(), ec.message()));
  }
}

void RunFolder::write_json(const std::string& name, const nlohmann::json& value) const {
  write_text(name, value.dump(2) + "\n");
}

SeriesTable::SeriesTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void SeriesTable::add_row(const std::vector<double>& values) {
  ONTOGENY_CHECK(values.size() == columns_.size(), "SeriesTable: row has {} values, expected {}",
                 values.size(), columns_.size());
  rows_.push_back(values);
}

std::vector<double> SeriesTable::column(const std::string& name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  ONTOGENY_CHECK(it != columns_.end(), "SeriesTable: no column {}", name);
  const auto c = static_cast<std::size_t>(it - columns_.begin());
  std::vector<double> out;
  out.reserve(rows_.size());
  for (const auto& r : rows_) out.push_back(r[c]);
  return out;
}

std::string SeriesTable::to_csv() const {
  std::string out;
  for (std::size_t c = 0; c < columns_.size(); ++c) out += (c ? "," : "") + columns_[c];
  out += "\n";
  for (const auto& r : rows_) {
    for (std::size_t c = 0; c < r.size(); ++c) {
      if (c) out += ",";
      // Shortest text that reads back to the same double; empty for "no value".
      if (std::isfinite(r[c])) out += fmt::format("{}", r[c]);
    }
    out += "\n";
  }
  return out;
}

}  // namespace ontogeny::core
