// The studio in a GLFW window: the render loop, and the mouse and keys with MuJoCo's
// viewer conventions (left drag rotate, right drag pan, scroll zoom, double-click
// select, Ctrl+drag push the selected link; space pause, backspace reset, right arrow
// step), plus R re-plan, +/- speed, F12 screenshot, and files dropped on the window
// (.json: settings, anything else: an MJCF). Input over the ImGui panel goes to ImGui.
//
// The loop never waits for a planner: each frame polls the session (which only copies
// the newest published plan's pointer), advances the simulation by the frame's wall time
// and draws. With a script, the script's commands run between frames.
#pragma once

#include "app/studio/session.h"
#include "app/studio/session_script.h"

namespace has::studio {

struct WindowOptions {
  int width = 1280, height = 800;
  int samples = 0;     // multisampling of the window (software GL pays for it per pixel)
  bool vsync = true;
};

// Returns the process exit code: 0, or 1 after printing why (no display, a script error).
int run_window(StudioSession& session, const WindowOptions& options, ScriptRunner* script);

// Empty when a display seems available, else the explanation to print.
std::string no_display_reason();

}  // namespace has::studio
