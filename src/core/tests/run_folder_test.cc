#include "core/run_folder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/check.h"

namespace ontogeny::core {
namespace {

TEST(RunFolder, WritesFilesAtomically) {
  const auto dir = std::filesystem::temp_directory_path() / "ontogeny_run_folder_test";
  std::filesystem::remove_all(dir);
  const RunFolder folder = RunFolder::open(dir / "nested");
  folder.write_json("summary.json", {{"complete", true}});
  std::ifstream in(folder.file("summary.json"));
  EXPECT_EQ(nlohmann::json::parse(in)["complete"], true);
  // Only the file itself is left beside the folder's lock: no probe, no temporary.
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder.path())) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{".ontogeny.lock", "summary.json"}));
  std::filesystem::remove_all(dir);
}

TEST(RunFolder, AFolderInUseIsRefusedNamingTheHolderUntilItIsReleased) {
  const auto dir = std::filesystem::temp_directory_path() / "ontogeny_run_folder_lock_test";
  std::filesystem::remove_all(dir);
  {
    const RunFolder first = RunFolder::open(dir);
    const RunFolder copy = first;  // copies share the lock
    try {
      RunFolder::open(dir);
      FAIL() << "expected a RunFolderError";
    } catch (const RunFolderError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("is in use by another run (process " +
                                                 std::to_string(::getpid()) + ")"));
    }
  }
  EXPECT_NO_THROW(RunFolder::open(dir));  // released with the last copy
  std::filesystem::remove_all(dir);
}

TEST(RunFolder, UnwritableFolderIsAClearError) {
  if (::geteuid() == 0) {
    // root writes anywhere; use a path under a regular file, which no one can create.
    const auto file = std::filesystem::temp_directory_path() / "ontogeny_plain_file";
    { std::ofstream(file) << "x"; }
    try {
      RunFolder::open(file / "run");
      FAIL() << "expected RunFolderError";
    } catch (const RunFolderError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(file.string()));
    }
    std::filesystem::remove(file);
  }
  EXPECT_THROW(RunFolder::open("/proc/ontogeny-cannot-be-here"), RunFolderError);
}

TEST(SeriesTable, CsvReadsBackToTheSameNumbers) {
  SeriesTable t({"movement", "error"});
  t.add_row({1, 0.1});
  t.add_row({2, 1.0 / 3.0});
  EXPECT_THROW(t.add_row({1}), InternalError);
  std::stringstream csv(t.to_csv());
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "movement,error");
  std::getline(csv, line);
  std::getline(csv, line);
  EXPECT_EQ(std::stod(line.substr(line.find(',') + 1)), 1.0 / 3.0);  // shortest round-trip text
  EXPECT_EQ(t.column("error")[1], 1.0 / 3.0);
  EXPECT_THROW(t.column("speed"), InternalError);
}

}  // namespace
}  // namespace ontogeny::core
