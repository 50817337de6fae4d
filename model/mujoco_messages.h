// MuJoCo's messages as the project's. By default MuJoCo prints a warning to stdout and
// goes on (a motor with ctrlrange="nan 1" is then silently unlimited), and on an error
// it prints and exits the process. The handlers installed here turn mju_error into a
// thrown ModelError ("MuJoCo error: ...") and collect mju_warning messages per thread,
// so that load_ankle_model refuses a model whose compilation warned, and a caller of
// mj_step can show what MuJoCo said (take_mujoco_warnings).
#pragma once

#include <string>
#include <vector>

namespace has {

// Installs mju_user_error and mju_user_warning (process-wide; once, thread-safe).
void install_mujoco_message_handlers();

// The warnings MuJoCo gave on this thread since the last call, oldest first.
std::vector<std::string> take_mujoco_warnings();

}  // namespace has
