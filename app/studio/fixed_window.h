// The flags of the studio's fixed windows (the panel, the plots, the status bar): the
// layout places them (studio_layout.h), so the user never moves or resizes them, and
// they draw no background of their own. The frame is cleared to ImGui's window colour
// instead (StudioUi::draw): under software rendering every blended pixel of a window
// background is paid for, and these three cover most of the frame.
#pragma once

#include <imgui.h>

namespace has::studio {

inline constexpr ImGuiWindowFlags kFixedWindowFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground;

}  // namespace has::studio
