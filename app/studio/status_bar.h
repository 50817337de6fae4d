// The status bar along the bottom of the studio's window, of a fixed height
// (studio_layout.h): the planner's state, the run (time, speed, mode, MPC readout, the
// recording), then the newest message or error, wrapped. Nothing here moves a control:
// the panel above never changes its layout with what the bar says.
#pragma once

#include <imgui.h>

#include "app/studio/panel.h"
#include "app/studio/session.h"

namespace has::studio {

void draw_status_bar(StudioSession& session, PanelState& state, ImVec2 pos, ImVec2 size);

}  // namespace has::studio
