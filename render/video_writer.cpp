#include "render/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "files/atomic_file.h"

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

// Reads what is left in `fd` from its start (at most 64 KiB), without trailing newlines.
std::string read_back(int fd) {
  std::string text;
  if (fd >= 0 && lseek(fd, 0, SEEK_SET) == 0) {
    char buf[4096];
    ssize_t n;
    while ((n = read(fd, buf, sizeof buf)) > 0 && text.size() < 64 * 1024)
      text.append(buf, static_cast<std::size_t>(n));
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

// Runs a program to completion with stdin from /dev/null; its stdout and stderr
// together in *output. Returns the wait status, or -1 when it could not start.
int run_to_completion(std::vector<std::string> args, std::string* output) {
  const int out_fd = memfd_create("has-child-output", MFD_CLOEXEC);
  if (out_fd < 0) return -1;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out_fd, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = -1;
  if (rc == 0) {
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  *output = read_back(out_fd);
  close(out_fd);
  return status;
}

// Free bytes for an unprivileged writer on the file system holding `folder`.
unsigned long long free_bytes(const std::string& folder) {
  struct statvfs fs;
  if (statvfs(folder.c_str(), &fs) != 0) return 0;
  return static_cast<unsigned long long>(fs.f_bavail) * fs.f_frsize;
}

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

  // ffprobe checks the encoded file before it replaces anything (finish()).
  ffprobe_ = find_on_path("ffprobe");
  if (ffprobe_.empty())
    throw RenderError(what + "ffprobe was not found on PATH; install ffmpeg (e.g. apt-get "
                      "install ffmpeg), which brings both, to write videos");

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

  try {
    staged_ = std::make_unique<files::StagedFile>(path);
  } catch (const files::FileError& e) {
    throw RenderError(what + e.step() + ": " + errno_text(e.error()));
  }
  folder_ = dir.string();

  // ffmpeg's stderr goes to an anonymous temporary file: no pipe to drain while we
  // write frames, so no deadlock however much it prints.
  std::string err_template =
      (std::filesystem::temp_directory_path() / "has-ffmpeg-stderr-XXXXXX").string();
  stderr_fd_ = mkostemp(err_template.data(), O_CLOEXEC);
  if (stderr_fd_ < 0) {
    const int err = errno;
    staged_.reset();
    throw RenderError(what + "cannot create a temporary file for ffmpeg's messages: " +
                      errno_text(err));
  }
  unlink(err_template.c_str());

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    const int err = errno;
    close(stderr_fd_);
    staged_.reset();
    throw RenderError(what + "cannot create a pipe to ffmpeg: " + errno_text(err));
  }

  const std::string size = size_text(width, height), rate = fps_text(fps);
  std::vector<std::string> args = {ffmpeg,   "-loglevel", "error",    "-y",     "-f",
                                   "rawvideo", "-pix_fmt", "rgb24",   "-s",     size,
                                   "-r",     rate,        "-i",       "-",      "-c:v",
                                   "libx264", "-preset",  "veryfast", "-pix_fmt", "yuv420p",
                                   "-movflags", "+faststart", "-f", "mp4", staged_->temporary()};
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
    staged_.reset();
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
  staged_.reset();  // removes the unfinished file
  done_ = true;
}

std::string VideoWriter::wait_for_ffmpeg(int* status) {
  *status = -1;
  if (pid_ > 0) {
    while (waitpid(pid_, status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  return read_back(stderr_fd_);
}

std::string VideoWriter::check_encoded_file() const {
  const std::string expected = std::to_string(width_) + "," + std::to_string(height_) + "," +
                               std::to_string(frames_);
  std::string probe;
  const int status = run_to_completion(
      {ffprobe_, "-v", "error", "-select_streams", "v:0", "-count_packets", "-show_entries",
       "stream=width,height,nb_read_packets", "-of", "csv=p=0", staged_->temporary()},
      &probe);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && probe == expected) return {};
  std::ostringstream why;
  why << "ffmpeg exited normally, but its file is not the complete video (ffprobe expected "
      << "width,height,frames " << expected << ", found "
      << (probe.empty() ? std::string("nothing") : "\"" + probe + "\"") << ")";
  const unsigned long long left = free_bytes(folder_);
  why << "; " << folder_ << " has " << left / 1024 << " KiB free"
      << (left < 1024 * 1024 ? ": the disk is full" : "");
  return why.str();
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

void VideoWriter::finish(files::StagedFile* companion) {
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
  if (!ok) {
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
  if (const std::string problem = check_encoded_file(); !problem.empty()) {
    abort();
    throw RenderError("cannot write video " + path_ + ": " + problem +
                      (messages.empty() ? "" : "; ffmpeg said: " + messages));
  }
  try {
    if (companion) files::commit_together({staged_.get(), companion});
    else staged_->commit();
  } catch (const files::FileError& e) {
    abort();
    throw RenderError("cannot write video " + path_ + ": " + e.what());
  }
  staged_.reset();
  if (stderr_fd_ >= 0) close(stderr_fd_);
  stderr_fd_ = -1;
  done_ = true;
}

}  // namespace has
