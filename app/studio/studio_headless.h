// The studio without a display: the same frames (MuJoCo view and ImGui panel) drawn
// offscreen through OSMesa, ImGui with its OpenGL2 back-end only (there is no platform
// back-end: the display size and frame time are set here). It runs a session script;
// pictures are drawn only when the script asks for them (screenshot, recording, play).
#pragma once

#include "app/studio/session.h"
#include "app/studio/session_script.h"

namespace has::studio {

struct HeadlessOptions {
  int width = 1280, height = 800;  // the frame, within the OSMesa and MJCF limits
};

// Returns the process exit code: 0, or 1 after printing why.
int run_headless(StudioSession& session, const HeadlessOptions& options, ScriptRunner& script);

}  // namespace has::studio
