#include "render/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

extern char** environ;

namespace has {
namespace {

std::string errno_text(int err) { return std::strerror(err); }

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

std::string fps_text(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", fps);
  return buf;
}

// Blocks SIGPIPE for this thread while alive; on exit discards a SIGPIPE raised meanwhile
// (unless one was already pending before) and restores the thread's signal mask.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
  }
  ~SigpipeBlock() {
    if (!was_pending_) {
      sigset_t pending;
      sigpending(&pending);
      if (sigismember(&pending, SIGPIPE) == 1) {
        const timespec zero{0, 0};
        while (sigtimedwait(&set_, nullptr, &zero) < 0 && errno == EINTR) {
        }
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;

 private:
  sigset_t set_, old_;
  bool was_pending_ = false;
};

bool is_executable_file(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(path.c_str(), X_OK) == 0;
}

std::atomic<unsigned> partial_counter{0};

}  // namespace

std::string find_on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return is_executable_file(program) ? program : "";
  const char* env = std::getenv("PATH");
  const std::string path = env ? env : "/bin:/usr/bin";
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find(':', start);
    if (end == std::string::npos) end = path.size();
    // An empty PATH entry means the current folder.
    std::string candidate = end > start ? path.substr(start, end - start) : std::string(".");
    candidate += '/';
    candidate += program;
    if (is_executable_file(candidate)) return candidate;
    start = end + 1;
  }
  return {};
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height), fps_(fps) {
  const std::string what = "cannot write video " + path + ": ";
  if (width <= 0 || height <= 0)
    throw RenderError(what + "the frame size must be positive, got " + size_text(width, height));
  if (width % 2 != 0 || height % 2 != 0)
    throw RenderError(what + "width and height must be even for H.264 in yuv420p (chroma is "
                      "stored at half resolution), got " + size_text(width, height));
  if (!std::isfinite(fps) || fps <= 0.0)
    throw RenderError(what + "the frame rate must be positive, got " + fps_text(fps));

  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) {
    const char* env = std::getenv("PATH");
    throw RenderError(what + "ffmpeg was not found on PATH (" + (env ? env : "unset") +
                      "); install ffmpeg (e.g. apt-get install ffmpeg) to write videos");
  }

  // The output folder, before anything starts.
  const std::filesystem::path target(path);
  if (target.filename().empty())
    throw RenderError(what + "the path names a folder, not a file");
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  struct stat st;
  if (stat(dir.c_str(), &st) != 0) {
    const int err = errno;
    throw RenderError(what + "the output folder " + dir.string() +
                      (err == ENOTDIR ? " is not a folder (a part of it is a file)"
                                      : std::string(" does not exist (") + errno_text(err) + ")"));
  }
  if (!S_ISDIR(st.st_mode))
    throw RenderError(what + "the output folder " + dir.string() + " is not a folder");
  if (access(dir.c_str(), W_OK | X_OK) != 0)
    throw RenderError(what + "the output folder " + dir.string() + " is not writable");
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw RenderError(what + "a folder of that name exists");

  partial_ = (dir / (std::string(".") + target.filename().string() + ".partial-" + std::to_string(getpid()) +
                     "-" + std::to_string(partial_counter++) + ".mp4"))
                 .string();

  // ffmpeg's stderr goes to an anonymous temporary file: no pipe to drain while we
  // write frames, so no deadlock however much it prints.
  std::string err_template =
      (std::filesystem::temp_directory_path() / "has-ffmpeg-stderr-XXXXXX").string();
  stderr_fd_ = mkostemp(err_template.data(), O_CLOEXEC);
  if (stderr_fd_ < 0)
    throw RenderError(what + "cannot create a temporary file for ffmpeg's messages: " +
                      errno_text(errno));
  unlink(err_template.c_str());

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    const int err = errno;
    close(stderr_fd_);
    throw RenderError(what + "cannot create a pipe to ffmpeg: " + errno_text(err));
  }

  const std::string size = size_text(width, height), rate = fps_text(fps);
  std::vector<std::string> args = {ffmpeg,   "-loglevel", "error",    "-y",     "-f",
                                   "rawvideo", "-pix_fmt", "rgb24",   "-s",     size,
                                   "-r",     rate,        "-i",       "-",      "-c:v",
                                   "libx264", "-preset",  "veryfast", "-pix_fmt", "yuv420p",
                                   "-movflags", "+faststart", partial_};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, stderr_fd_, STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const int rc = posix_spawn(&pid_, ffmpeg.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    close(stderr_fd_);
    pid_ = -1;
    throw RenderError(what + "cannot start " + ffmpeg + ": " + errno_text(rc));
  }
  stdin_fd_ = fds[1];
}

VideoWriter::~VideoWriter() {
  if (!done_) abort();
}

void VideoWriter::abort() noexcept {
  if (stdin_fd_ >= 0) close(stdin_fd_);
  stdin_fd_ = -1;
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  if (stderr_fd_ >= 0) close(stderr_fd_);
  stderr_fd_ = -1;
  if (!partial_.empty()) unlink(partial_.c_str());
  done_ = true;
}

std::string VideoWriter::wait_for_ffmpeg(int* status) {
  *status = -1;
  if (pid_ > 0) {
    while (waitpid(pid_, status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  std::string text;
  if (stderr_fd_ >= 0 && lseek(stderr_fd_, 0, SEEK_SET) == 0) {
    char buf[4096];
    ssize_t n;
    while ((n = read(stderr_fd_, buf, sizeof buf)) > 0 && text.size() < 64 * 1024)
      text.append(buf, static_cast<std::size_t>(n));
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

void VideoWriter::add_frame(const Image& frame) {
  if (done_) throw RenderError("cannot add a frame to video " + path_ + ": it is finished");
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgb.size() != static_cast<std::size_t>(width_) * height_ * 3)
    throw RenderError("cannot add a frame to video " + path_ + ": the frame is " +
                      size_text(frame.width, frame.height) + ", the video " +
                      size_text(width_, height_));
  const unsigned char* p = frame.rgb.data();
  std::size_t left = frame.rgb.size();
  int err = 0;
  {
    SigpipeBlock block;
    while (left > 0) {
      const ssize_t n = write(stdin_fd_, p, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        err = errno;
        break;
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  if (err != 0) {
    close(stdin_fd_);
    stdin_fd_ = -1;
    int status = 0;
    const std::string messages = wait_for_ffmpeg(&status);
    abort();
    throw RenderError("cannot write video " + path_ + ": ffmpeg stopped reading frames (" +
                      errno_text(err) + ")" + (messages.empty() ? "" : ": " + messages));
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (done_) throw RenderError("cannot finish video " + path_ + ": it is already finished");
  if (frames_ == 0) {
    abort();
    throw RenderError("cannot write video " + path_ + ": no frames were added");
  }
  close(stdin_fd_);
  stdin_fd_ = -1;
  int status = 0;
  const std::string messages = wait_for_ffmpeg(&status);
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  struct stat st;
  if (!ok || stat(partial_.c_str(), &st) != 0 || st.st_size == 0) {
    std::ostringstream why;
    if (WIFEXITED(status))
      why << "ffmpeg exited with status " << WEXITSTATUS(status);
    else if (WIFSIGNALED(status))
      why << "ffmpeg was killed by signal " << WTERMSIG(status);
    else
      why << "ffmpeg wrote no file";
    if (!messages.empty()) why << ": " << messages;
    abort();
    throw RenderError("cannot write video " + path_ + ": " + why.str());
  }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    abort();
    throw RenderError("cannot write video " + path_ + ": cannot move it into place: " +
                      errno_text(err));
  }
  partial_.clear();
  if (stderr_fd_ >= 0) close(stderr_fd_);
  stderr_fd_ = -1;
  done_ = true;
}

}  // namespace has
