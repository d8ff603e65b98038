#pragma once
// An H.264 MP4 file written frame by frame through Debian's ffmpeg program: raw RGB frames go
// down a pipe to `ffmpeg -f rawvideo ... -c:v libx264 -pix_fmt yuv420p`. No codec library is
// linked; a machine without ffmpeg still runs everything but video.

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace ontogeny::core {

// Why no video can be made here ("ffmpeg not found ..."), or nullopt when `ffmpeg` runs and
// offers the libx264 encoder. $ONTOGENY_FFMPEG names another program (tests use it).
std::optional<std::string> video_unavailable();

class VideoEncoder {
 public:
  // Starts ffmpeg writing `file` (replaced if there) from width x height RGB frames shown at
  // `fps` frames per second; width and height must be even. Throws std::runtime_error naming the
  // program when it cannot be started.
  VideoEncoder(const std::filesystem::path& file, int width, int height, double fps);
  // Closes the pipe and waits for ffmpeg (errors are not reported here: call finish()).
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Sends one frame (3 * width * height bytes, top row first). False, and error() says why,
  // once ffmpeg has gone (a full disk, a crash): later frames are dropped, the run goes on.
  bool write_frame(const std::uint8_t* rgb);
  // Ends the stream and waits for ffmpeg. "" when the file was written, else why not (with the
  // last lines ffmpeg printed).
  std::string finish();
  int frames() const { return frames_; }
  const std::string& error() const { return error_; }

 private:
  std::string ffmpeg_log() const;
  int width_, height_;
  int frames_ = 0;
  int pipe_fd_ = -1;
  pid_t pid_ = -1;
  std::filesystem::path log_;
  std::string error_;
};

}  // namespace ontogeny::core
