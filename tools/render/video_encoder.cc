#include "tools/render/video_encoder.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace fleet::render {
namespace {

std::string format_fps(double fps) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", fps);
  return text;
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& out_path, int width, int height, double fps,
                           const std::string& ffmpeg)
    : out_path_(out_path), width_(width), height_(height) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    throw std::runtime_error(std::string("cannot start ffmpeg: socketpair: ") + std::strerror(errno));
  }
  // A big send buffer lets ffmpeg and the renderer overlap on whole frames.
  const int buffer_bytes = 4 << 20;
  ::setsockopt(fds[0], SOL_SOCKET, SO_SNDBUF, &buffer_bytes, sizeof buffer_bytes);
  ::shutdown(fds[1], SHUT_WR);

  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<std::string> args{ffmpeg,    "-hide_banner", "-loglevel", "error",   "-nostats",
                                "-f",      "rawvideo",     "-pix_fmt",  "rgb24",   "-s",
                                size,      "-r",           format_fps(fps), "-i",  "-",
                                "-c:v",    "libx264",      "-preset",   "veryfast", "-pix_fmt",
                                "yuv420p", "-y",           out_path};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const int error = ::posix_spawnp(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (error != 0) {
    ::close(fds[0]);
    pid_ = -1;
    throw std::runtime_error("cannot start '" + ffmpeg + "': " + std::strerror(error));
  }
  fd_ = fds[0];
}

VideoEncoder::~VideoEncoder() {
  if (fd_ >= 0) ::close(fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    wait_child();
    std::remove(out_path_.c_str());
  }
}

void VideoEncoder::write(const Image& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw std::runtime_error("video frame is " + std::to_string(frame.width) + "x" +
                             std::to_string(frame.height) + ", the video " +
                             std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (fd_ < 0) throw std::runtime_error("video '" + out_path_ + "' is already finished");
  send_all(frame.rgb.data(), frame.rgb.size());
  ++frames_;
}

void VideoEncoder::send_all(const uint8_t* data, size_t size) {
  while (size > 0) {
    const ssize_t sent = ::send(fd_, data, size, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      const int status = wait_child();
      std::remove(out_path_.c_str());
      throw std::runtime_error("ffmpeg stopped reading frames for '" + out_path_ + "' (" + reason +
                               ", ffmpeg exit status " + std::to_string(status) + ")");
    }
    data += sent;
    size -= static_cast<size_t>(sent);
  }
}

void VideoEncoder::finish() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (pid_ <= 0) return;
  const int status = wait_child();
  if (status != 0) {
    std::remove(out_path_.c_str());
    throw std::runtime_error("ffmpeg failed writing '" + out_path_ + "' (exit status " +
                             std::to_string(status) + ")");
  }
}

int VideoEncoder::wait_child() {
  int status = 0;
  pid_t done = -1;
  do {
    done = ::waitpid(pid_, &status, 0);
  } while (done < 0 && errno == EINTR);
  pid_ = -1;
  if (done < 0) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace fleet::render
