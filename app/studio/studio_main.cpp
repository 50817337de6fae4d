#include "app/studio/studio_main.h"

#include <cstdio>
#include <memory>
#include <optional>

#include "app/studio/session.h"
#include "app/studio/session_script.h"
#include "app/studio/studio_headless.h"
#include "app/studio/studio_window.h"
#include "scenario/scenario_json.h"

namespace has::studio {
namespace {

void explain_no_display(const std::string& reason) {
  std::fprintf(stderr,
               "hybrid-studio: error: %s.\n"
               "  Without a display, run the studio headless from a session script:\n"
               "    hybrid-studio studio --headless --script SESSION.txt [SETTINGS.json]\n"
               "  or give it a virtual display: xvfb-run -a -s \"-screen 0 1280x800x24\" hybrid-studio studio\n"
               "  Pictures of a scenario without the studio: hybrid-studio screenshot SCENARIO.json --out F.png,\n"
               "  hybrid-studio record SCENARIO.json --out F.mp4 (see docs/user-guide.md).\n",
               reason.c_str());
}

}  // namespace

int run_studio(const StudioOptions& options) {
  if (options.headless && options.script.empty()) {
    std::fprintf(stderr, "hybrid-studio: error: --headless needs --script (a session to run)\n");
    return 1;
  }
  // Checked first, so that a machine without a display hears so at once.
  if (!options.headless) {
    if (const std::string reason = no_display_reason(); !reason.empty()) {
      explain_no_display(reason);
      return 1;
    }
  }
  try {
    const Scenario initial = options.settings.empty() ? paper_case(1) : load_scenario(options.settings);
    std::optional<ScriptRunner> script;
    if (!options.script.empty()) script.emplace(load_script(options.script), options.script);
    StudioSession session(initial);
    if (options.headless) {
      return run_headless(session, HeadlessOptions{options.width, options.height}, *script);
    }
    WindowOptions window;
    window.width = options.width;
    window.height = options.height;
    window.samples = options.samples;
    return run_window(session, window, script ? &*script : nullptr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hybrid-studio: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace has::studio
