// `hybrid-studio studio`: the interactive studio, in a window or headless.
//   hybrid-studio studio [SETTINGS.json] [--script FILE] [--headless] [--size WxH]
// SETTINGS is a scenario file (default: the paper's Case 1); the script drives the
// session (app/studio/session_script.h). Without a display the window cannot open:
// the studio says so and names the headless commands.
#pragma once

#include <string>

namespace has::studio {

struct StudioOptions {
  std::string settings;     // "" = paper_case(1)
  std::string script;       // "" = interactive
  bool headless = false;
  int width = 1280, height = 800;
  int samples = 0;
};

// The process exit code; every failure prints one line naming the problem.
int run_studio(const StudioOptions& options);

}  // namespace has::studio
