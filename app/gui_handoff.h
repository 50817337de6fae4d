// The hand-off from the lean `hybrid-studio` to `hybrid-studio-gui`: the commands that
// draw (studio, record, screenshot, reproduce, merge, figure) live in the second
// executable, installed beside the first, so that plan, certify and sweep processes
// load no GL and no plotting library. Users keep typing `hybrid-studio COMMAND`; `plan`
// runs `figure` as a child process for a tracking scenario.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace has {

// The commands hybrid-studio-gui carries out, with their one-line help.
struct GuiCommand {
  std::string_view name;
  std::string_view help;
};
inline constexpr GuiCommand kGuiCommands[] = {
    {"studio", "Open the interactive studio (window, or headless with a script)"},
    {"record", "Record an MP4 of a scenario run on the plant"},
    {"screenshot", "Render a still of a scenario"},
    {"reproduce", "Reproduce the paper's experiments"},
    {"merge", "Merge a sweep's results: one CSV table, the Pareto front and a heat map as PNG"},
    {"figure", "Draw a plan folder's tracking figure (reference and angle, torques, spectra) as PNG"},
};

bool is_gui_command(std::string_view name);

// `name` in the folder of the running executable (/proc/self/exe); without /proc,
// `name` alone (execvp then searches PATH).
std::string sibling_executable(const std::string& name);

// Replaces this process by hybrid-studio-gui with the same arguments and environment.
// Returns only on failure, with 127 after printing why (the path it looked for).
int exec_gui(char** argv);

// Runs hybrid-studio-gui with `arguments` (after its own name) as a child process,
// sharing this one's stdout and stderr, and waits for it. Empty when it exited 0,
// otherwise why not ("exited with status 1", "killed by signal 9", "cannot start
// PATH: ..."); the child prints its own error line.
std::string run_gui_child(const std::vector<std::string>& arguments);

}  // namespace has
