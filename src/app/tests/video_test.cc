// `ontogeny run --video`: a short handeye run writes an H.264 video.mp4 whose frame count
// (ffprobe's) keeps to video.max_frames, embedded in the report; the same run without video
// measures the same summary and writes the files it always did; a missing ffmpeg is refused
// before anything is written (exit 2), and one that fails mid-run costs the video, never the
// run's results.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/testing/run_program.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Result = ontogeny::core::testing::ProgramResult;

// The shortest handeye run that moves an arm (the conformance kit's).
const std::string kShortHandeye =
    "run handeye --quiet --set handeye.arms=left --set handeye.movements=4 "
    "--set handeye.test_every=2 --set handeye.test_positions=2 --set vm.babble_movements=30 "
    "--set vm.refinements=5";
constexpr int kMaxFrames = 40;

Result run(const std::string& env, const std::string& args) {
  return ontogeny::core::testing::run_shell(env + " " + ONTOGENY_BINARY + " " + args + " 2>&1");
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("ontogeny_video_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The summary without its wall-clock fields.
nlohmann::json measured(nlohmann::json summary) {
  summary.erase("wall_seconds");
  summary.erase("real_time_factor");
  return summary;
}

bool have_ffmpeg() {
  return ontogeny::core::testing::run_shell(
             "command -v ffmpeg >/dev/null && command -v ffprobe "
             ">/dev/null")
             .exit_code == 0;
}

// The video's decoded frame count and codec, as ffprobe reports them ("frames codec").
std::string probe(const fs::path& video) {
  return ontogeny::core::testing::run_shell(
             "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
             "stream=nb_read_frames,codec_name -of default=noprint_wrappers=1 " +
             video.string())
      .output;
}

int frames_of(const std::string& probed) {
  const auto at = probed.find("nb_read_frames=");
  return at == std::string::npos ? -1 : std::atoi(probed.c_str() + at + 15);
}

TEST(Video, ShortRunMakesABoundedH264VideoAndTheSameSummary) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed (Debian package ffmpeg)";
  const fs::path with = scratch("with"), without = scratch("without");
  Result r = run("", kShortHandeye + " --video --set video.period_s=0.02 --set video.max_frames=" +
                         std::to_string(kMaxFrames) + " --out " + with.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("warning")));
  ASSERT_TRUE(fs::exists(with / "video.mp4"));
  EXPECT_GT(fs::file_size(with / "video.mp4"), 1000u);
  const std::string probed = probe(with / "video.mp4");
  EXPECT_THAT(probed, HasSubstr("codec_name=h264"));
  const int frames = frames_of(probed);
  EXPECT_GT(frames, 0) << probed;
  EXPECT_LE(frames, kMaxFrames) << probed;
  const std::string report = read_text(with / "report.html");
  EXPECT_THAT(report, HasSubstr("<video class=\"ontogeny-video\""));
  EXPECT_THAT(report, HasSubstr("src=\"video.mp4\""));
  EXPECT_TRUE(read_json(with / "config.json")["video"]["record"].get<bool>());

  r = run("", kShortHandeye + " --out " + without.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(measured(read_json(with / "summary.json")),
            measured(read_json(without / "summary.json")));
  EXPECT_EQ(read_text(with / "series.csv"), read_text(without / "series.csv"));
  EXPECT_FALSE(fs::exists(without / "video.mp4"));
  EXPECT_FALSE(read_json(without / "config.json").contains("video"));
  EXPECT_THAT(read_text(without / "report.html"), ::testing::Not(HasSubstr("<video")));
  fs::remove_all(with);
  fs::remove_all(without);
}

TEST(Video, MissingFfmpegIsRefusedBeforeAnythingIsWritten) {
  const fs::path out = scratch("missing");
  const Result r =
      run("ONTOGENY_FFMPEG=/nonexistent/ffmpeg", kShortHandeye + " --video --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("video.record"));
  EXPECT_THAT(r.output, HasSubstr("/nonexistent/ffmpeg"));
  EXPECT_FALSE(fs::exists(out / "config.json"));
}

// An ffmpeg that offers libx264 but dies at once: the run completes, says the video is lost.
TEST(Video, FfmpegFailingCostsOnlyTheVideo) {
  const fs::path out = scratch("failing");
  const fs::path fake = scratch("fake_ffmpeg");
  {
    std::ofstream f(fake);
    f << "#!/bin/sh\ncase \"$*\" in *-encoders*) echo ' V..... libx264'; exit 0;; esac\n"
         "echo 'fake ffmpeg: no space left' >&2; exit 1\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  const Result r =
      run("ONTOGENY_FFMPEG=" + fake.string(), kShortHandeye + " --video --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("warning: no video.mp4"));
  EXPECT_THAT(r.output, HasSubstr("fake ffmpeg: no space left"));
  EXPECT_TRUE(read_json(out / "summary.json")["complete"].get<bool>());
  EXPECT_THAT(read_text(out / "report.html"), ::testing::Not(HasSubstr("<video")));
  fs::remove_all(out);
  fs::remove(fake);
}

TEST(Video, BadVideoKeysAreRefusedByName) {
  const fs::path out = scratch("bad");
  Result r = run("", kShortHandeye + " --set video.max_frames=0 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("video.max_frames"));
  r = run("", kShortHandeye + " --set video.period_s=abc --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("video.period_s"));
  EXPECT_FALSE(fs::exists(out / "config.json"));
}

}  // namespace
