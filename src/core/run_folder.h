#pragma once
// The run folder every experiment writes (DESIGN.md): config.json, summary.json, series.csv,
// report.html and learned memory. Files are written atomically (temp file, then rename), so a
// run that is interrupted never leaves a half-written file behind.

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace ontogeny::core {

class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunFolder {
 public:
  // Creates `path` (and parents) if needed, proves it writable by writing and removing a probe
  // file, and locks it for this process (flock on its `.ontogeny.lock`, held while any copy of
  // the RunFolder lives), so that two runs never write into one folder. Throws RunFolderError
  // naming the path, or the process that holds the lock. Call before any simulation starts.
  static RunFolder open(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

  void write_text(const std::string& name, const std::string& content) const;
  // Removes these files if a previous run left them, so old results never sit beside new ones.
  void remove_stale(const std::vector<std::string>& names) const;
  void write_json(const std::string& name, const nlohmann::json& value) const;

 private:
  struct Lock;
  static std::shared_ptr<const Lock> lock(const std::filesystem::path& path);
  RunFolder(std::filesystem::path path, std::shared_ptr<const Lock> lock)
      : path_(std::move(path)), lock_(std::move(lock)) {}
  std::filesystem::path path_;
  std::shared_ptr<const Lock> lock_;
};

// Writes `content` to `file` through a temporary sibling and a rename. Throws RunFolderError.
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

// Removes the temporary file of a write_file_atomically in progress, if any. Async-signal-safe:
// for a handler that exits at once (a second Ctrl-C, a crash), so that no partial file stays.
void remove_unfinished_write() noexcept;

// A table of numbers with named columns, written as CSV. Rows are added in order.
class SeriesTable {
 public:
  explicit SeriesTable(std::vector<std::string> columns);
  void add_row(const std::vector<double>& values);  // a failed check if the width differs
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  std::vector<double> column(const std::string& name) const;  // a failed check if none
  std::string to_csv() const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace ontogeny::core
