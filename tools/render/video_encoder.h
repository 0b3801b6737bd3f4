// H.264 MP4 encoding by piping raw RGB frames into an `ffmpeg` child process
// (-f rawvideo -pix_fmt rgb24 ... -c:v libx264 -pix_fmt yuv420p). The child
// reads a socket on its stdin; writes use MSG_NOSIGNAL, so a dying ffmpeg is an
// exception here, never a SIGPIPE.
#pragma once

#include <string>
#include <sys/types.h>

#include "tools/render/image.h"

namespace fleet::render {

class VideoEncoder {
 public:
  // Starts ffmpeg; throws std::runtime_error when it cannot be started.
  VideoEncoder(const std::string& out_path, int width, int height, double fps,
               const std::string& ffmpeg = "ffmpeg");
  // Without finish(): stops ffmpeg, waits for it and removes the partial file.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Throws std::runtime_error when the frame has the wrong size or ffmpeg stopped reading.
  void write(const Image& frame);
  // Closes the stream and waits; throws std::runtime_error if ffmpeg failed.
  void finish();
  long frames_written() const { return frames_; }

 private:
  void send_all(const uint8_t* data, size_t size);
  int wait_child();

  std::string out_path_;
  int width_{};
  int height_{};
  int fd_{-1};
  pid_t pid_{-1};
  long frames_{};
};

}  // namespace fleet::render
