// MuJoCo's own error path: with our handlers an error is an exception and a warning is kept,
// never a "Press Enter to exit" prompt, an exit, or MUJOCO_LOG.TXT in the working directory.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "sim/errors.h"
#include "sim/object_file.h"

namespace ontogeny::sim {
namespace {

namespace fs = std::filesystem;

// Runs the test body in a scratch working directory, where MuJoCo would write its log.
class InScratchFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    before_ = fs::current_path();
    dir_ = fs::temp_directory_path() / ("ontogeny_mujoco_errors_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    fs::current_path(dir_);
    install_mujoco_handlers();
  }
  void TearDown() override {
    EXPECT_FALSE(fs::exists(dir_ / "MUJOCO_LOG.TXT"));
    fs::current_path(before_);
    fs::remove_all(dir_);
  }
  fs::path before_, dir_;
};

TEST_F(InScratchFolder, AMujocoErrorIsAnExceptionWithItsMessage) {
  try {
    mju_error("something impossible");
    FAIL() << "mju_error returned";
  } catch (const MujocoError& e) {
    EXPECT_STREQ(e.what(), "MuJoCo: something impossible");
  }
}

TEST_F(InScratchFolder, AFailedMujocoAllocationIsOutOfMemory) {
  EXPECT_THROW(mju_error("Could not allocate memory"), std::bad_alloc);
}

TEST_F(InScratchFolder, AWarningIsKeptNotPrintedOrLogged) {
  mju_warning("a warning to keep");
  EXPECT_EQ(last_mujoco_warning(), "a warning to keep");
}

TEST_F(InScratchFolder, AnErrorInsideMujocosVirtualFileSystemReachesTheCaller) {
  // The call the empty object file once made: MuJoCo errors on a zero-size virtual file.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  EXPECT_THROW(mj_makeEmptyFileVFS(vfs.get(), "empty.xml", 0), MujocoError);
  mj_deleteVFS(vfs.get());
}

TEST_F(InScratchFolder, AnEmptyObjectFileIsNamedNotPrompted) {
  { std::ofstream(dir_ / "empty.xml"); }
  try {
    load_object_file(dir_ / "empty.xml");
    FAIL() << "an empty object file loaded";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("empty.xml': is empty"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ontogeny::sim
