#include "app/gui_handoff.h"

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

}  // namespace has
