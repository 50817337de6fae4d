#include "app/gui_handoff.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace has {

bool is_gui_command(std::string_view name) {
  for (const GuiCommand& c : kGuiCommands)
    if (c.name == name) return true;
  return false;
}

std::string sibling_executable(const std::string& name) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return name;
  return (self.parent_path() / name).string();
}

int exec_gui(char** argv) {
  const std::string path = sibling_executable("hybrid-studio-gui");
  if (path.find('/') == std::string::npos)
    execvp(path.c_str(), argv);
  else
    execv(path.c_str(), argv);
  const int error = errno;
  std::fprintf(stderr, "hybrid-studio: error: %s needs %s: %s\n", argv[1], path.c_str(), std::strerror(error));
  return 127;
}

std::string run_gui_child(const std::vector<std::string>& arguments) {
  const std::string path = sibling_executable("hybrid-studio-gui");
  std::vector<std::string> words = {path};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);  // our lines first, then the child's
  pid_t pid = 0;
  const int error = path.find('/') == std::string::npos
                        ? posix_spawnp(&pid, path.c_str(), nullptr, nullptr, argv.data(), environ)
                        : posix_spawn(&pid, path.c_str(), nullptr, nullptr, argv.data(), environ);
  if (error != 0) return "cannot start " + path + ": " + std::strerror(error);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return "cannot wait for " + path + ": " + std::strerror(errno);
  }
  if (WIFEXITED(status)) {
    if (WEXITSTATUS(status) == 0) return "";
    // posix_spawn reports a failed exec as the child's exit status 127.
    return path + " exited with status " + std::to_string(WEXITSTATUS(status));
  }
  if (WIFSIGNALED(status)) return path + " was killed by signal " + std::to_string(WTERMSIG(status));
  return path + " ended abnormally";
}

}  // namespace has
