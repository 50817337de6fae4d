// The view overlay's text through ImGui (render/overlay_text.h): all of it in ImGui's
// background draw list, one batched draw after the 3D view, instead of a glBitmap per
// character (about 3.5 ms of the software-rendered frame). Framebuffer pixels (origin
// bottom left) become ImGui's display coordinates (origin top left) through the
// framebuffer's scale. Use within an ImGui frame, before ImGui::Render().
#pragma once

#include <string>

#include "render/overlay_text.h"

namespace has::studio {

class ImGuiOverlayText : public OverlayText {
 public:
  // fb_height: the framebuffer's height in pixels; scale: framebuffer pixels per
  // display unit (ImGui's DisplayFramebufferScale).
  ImGuiOverlayText(int fb_height, float scale_x, float scale_y);
  int width(const std::string& s) const override;
  int line_height() const override;
  void text(int x, int y, const std::string& s, const float rgb[3]) override;
  void block(int grid, const mjrRect& rect, const std::string& labels,
             const std::string& values) override;

 private:
  float fb_height_, scale_x_, scale_y_;
};

}  // namespace has::studio
