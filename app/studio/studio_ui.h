// One frame of the whole studio, the same in the window and headless: the ImGui panel on
// the left, the status bar along the bottom, the plots above it, the MuJoCo view in the
// rest (studio_layout.h), the F1 overlay of keys on top when asked; the view is drawn
// first, then ImGui on top through its OpenGL2 back-end (the one that works under OSMesa
// as well as GLX). The caller has made the GL context current, created the ImGui context
// and called the back-ends' NewFrame.
#pragma once

#include <imgui.h>
#include <mujoco/mujoco.h>

#include "app/studio/panel.h"
#include "app/studio/session.h"
#include "app/studio/studio_layout.h"
#include "app/studio/studio_plots.h"
#include "app/studio/studio_view.h"
#include "render/image.h"

namespace has::studio {

class StudioUi {
 public:
  StudioUi(bool offscreen, int width, int height);

  // Draws into the bound framebuffer of fb_width x fb_height pixels; ImGui's display
  // size (logical pixels) is io.DisplaySize.
  PanelRequests draw(StudioSession& session, int fb_width, int fb_height);

  // Pixels of the last frame, rows top first: the whole frame, or a region (in
  // framebuffer pixels, origin bottom left) padded with black where it leaves the frame.
  Image read_frame() const;
  Image read_region(const mjrRect& region) const;

  // Where the 3D view is: framebuffer pixels (origin bottom left) and ImGui's logical
  // coordinates (origin top left), for the mouse.
  const mjrRect& view_rect() const { return view_rect_; }
  ImVec2 view_min() const { return view_min_; }
  ImVec2 view_max() const { return view_max_; }

  // The regions of the last frame (logical pixels).
  const StudioLayout& layout() const { return layout_; }
  StudioView& view() { return view_; }
  PanelState& state() { return state_; }

 private:
  bool offscreen_;
  StudioView view_;
  StudioPanel panel_;
  StudioPlots plots_;
  PanelState state_;
  StudioLayout layout_;
  mjrRect view_rect_{0, 0, 0, 0};
  ImVec2 view_min_, view_max_;
  int fb_width_ = 0, fb_height_ = 0;
};

}  // namespace has::studio
