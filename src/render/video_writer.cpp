#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "rmpcatch/render/video.hpp"

extern char** environ;

namespace rmpcatch::render {

namespace {

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

// write() that reports a closed pipe as EPIPE instead of killing the process:
// SIGPIPE is blocked in this thread for the call and a pending one is consumed.
bool writeAll(int fd, const std::uint8_t* p, std::size_t n) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  bool ok = true;
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  if (!ok && errno == EPIPE) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

}  // namespace

std::string ffmpegProgram() {
  const char* env = std::getenv("RMPCATCH_FFMPEG");
  return env && *env ? std::string(env) : std::string("ffmpeg");
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps, const EncoderParams& enc)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw VideoError(path + ": video size must be positive and even (yuv420p), got " + std::to_string(width) + "x" +
                     std::to_string(height));
  }
  if (!(fps > 0)) throw VideoError(path + ": fps must be > 0");
  // ffmpeg's messages go to a file that is unlinked at once: only the open
  // descriptors keep it, so no exit path (a signal, kill -9) can leave it behind.
  char tmpl[] = "/tmp/rmpcatch-ffmpeg-XXXXXX";
  const int log_fd = mkostemp(tmpl, O_CLOEXEC);
  if (log_fd < 0) throw VideoError(path + ": cannot create a temporary file for ffmpeg's messages");
  ::unlink(tmpl);
  log_fd_ = log_fd;
  int pipe_fd[2];
  if (pipe2(pipe_fd, O_CLOEXEC) != 0) {  // dup2 onto stdin clears CLOEXEC in the child
    ::close(log_fd_);
    log_fd_ = -1;
    throw VideoError(path + ": pipe() failed: " + std::strerror(errno));
  }
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = fmt(fps);
  const std::string crf = std::to_string(enc.crf);
  std::vector<std::string> args = {enc.ffmpeg, "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", rate, "-i", "-",
                                   "-an", "-c:v", "libx264", "-preset", enc.preset, "-crf", crf,
                                   "-pix_fmt", "yuv420p", "-r", rate, path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, pipe_fd[0], 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, log_fd, 2);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, enc.ffmpeg.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(pipe_fd[0]);
  if (rc != 0) {
    ::close(pipe_fd[1]);
    ::close(log_fd_);
    log_fd_ = -1;
    throw VideoError(path + ": cannot start '" + enc.ffmpeg + "': " + std::strerror(rc) +
                     (rc == ENOENT ? " (is ffmpeg installed and on PATH?)" : ""));
  }
  pid_ = pid;
  fd_ = pipe_fd[1];
}

VideoWriter::~VideoWriter() {
  try {
    close();
  } catch (const VideoError&) {
  }
  closeLog();
}

std::string VideoWriter::errorTail() const {
  if (log_fd_ < 0) return "";
  std::string text;
  char buf[4096];
  for (off_t off = 0;;) {
    const ssize_t n = ::pread(log_fd_, buf, sizeof buf, off);
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    off += n;
  }
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

void VideoWriter::closeLog() {
  if (log_fd_ >= 0) ::close(log_fd_);
  log_fd_ = -1;
}

void VideoWriter::fail(const std::string& what) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int status = 0;
  if (pid_ > 0) waitpid(pid_, &status, 0);
  pid_ = -1;
  const std::string tail = errorTail();
  closeLog();
  throw VideoError(path_ + ": " + what + (tail.empty() ? "" : ": ffmpeg: " + tail));
}

void VideoWriter::write(const Image& frame) {
  if (fd_ < 0) throw VideoError(path_ + ": writer is closed");
  if (frame.width != width_ || frame.height != height_) {
    throw VideoError(path_ + ": frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                     ", video is " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  const std::size_t stride = static_cast<std::size_t>(3 * width_);
  const std::uint8_t* data = frame.rgb.data();
  if (frame.bottom_up) {
    flip_.resize(stride * height_);
    for (int r = 0; r < height_; ++r) {
      std::memcpy(flip_.data() + stride * r, frame.rgb.data() + stride * (height_ - 1 - r), stride);
    }
    data = flip_.data();
  }
  if (!writeAll(fd_, data, stride * height_)) fail("ffmpeg stopped accepting frames");
  ++frames_;
}

void VideoWriter::close() {
  if (pid_ < 0) return;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  const std::string tail = ok ? std::string() : errorTail();
  closeLog();
  if (!ok) {
    throw VideoError(path_ + ": ffmpeg failed (" +
                     (WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status)) : std::string("killed")) +
                     ")" + (tail.empty() ? "" : ": " + tail));
  }
}

}  // namespace rmpcatch::render
