#include "app/studio/studio_ui.h"

#include <GL/gl.h>

#include <algorithm>
#include <cstring>

#include <backends/imgui_impl_opengl2.h>

namespace has::studio {

StudioUi::StudioUi(bool offscreen, int width, int height)
    : offscreen_(offscreen), view_(offscreen, width, height) {}

PanelRequests StudioUi::draw(StudioSession& session, int fb_width, int fb_height) {
  fb_width_ = fb_width;
  fb_height_ = fb_height;
  ImGuiIO& io = ImGui::GetIO();
  const float w = io.DisplaySize.x, h = io.DisplaySize.y;
  const float scale_x = w > 0 ? fb_width / w : 1.0f, scale_y = h > 0 ? fb_height / h : 1.0f;
  const float panel_w = std::clamp(0.3f * w, 330.0f, 440.0f);
  const float plots_h = state_.show_plots ? std::clamp(0.34f * h, 200.0f, 340.0f) : 0.0f;
  view_min_ = ImVec2(panel_w, 0.0f);
  view_max_ = ImVec2(w, h - plots_h);
  view_rect_ = {static_cast<int>(panel_w * scale_x), static_cast<int>(plots_h * scale_y),
                std::max(0, fb_width - static_cast<int>(panel_w * scale_x)),
                std::max(0, fb_height - static_cast<int>(plots_h * scale_y))};

  ImGui::NewFrame();
  PanelRequests requests = panel_.draw(session, state_, ImVec2(0, 0), ImVec2(panel_w, h));
  if (state_.show_plots) plots_.draw(session, ImVec2(panel_w, h - plots_h), ImVec2(w - panel_w, plots_h));
  if (state_.reset_camera) {
    view_.reset_camera();
    state_.reset_camera = false;
  }
  state_.selected = view_.selected_name();
  ImGui::Render();

  view_.sync(session);
  view_.bind_framebuffer();
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb_width, fb_height);
  glClearColor(0.10f, 0.10f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  view_.render(session, view_rect_, state_.view);
  glViewport(0, 0, fb_width, fb_height);
  glActiveTexture(GL_TEXTURE0);  // see StudioView::render: ImGui draws on unit 0
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
  return requests;
}

Image StudioUi::read_frame() const { return read_region({0, 0, fb_width_, fb_height_}); }

Image StudioUi::read_region(const mjrRect& region) const {
  Image img;
  img.width = region.width;
  img.height = region.height;
  img.rgb.assign(static_cast<std::size_t>(region.width) * region.height * 3, 0);
  // The part of the region inside the frame.
  const int x0 = std::max(region.left, 0), y0 = std::max(region.bottom, 0);
  const int x1 = std::min(region.left + region.width, fb_width_);
  const int y1 = std::min(region.bottom + region.height, fb_height_);
  if (x1 <= x0 || y1 <= y0) return img;
  const int w = x1 - x0, h = y1 - y0;
  std::vector<unsigned char> rows(static_cast<std::size_t>(w) * h * 3);
  if (!offscreen_) glReadBuffer(GL_BACK);  // the frame just drawn, before the swap
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x0, y0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  // OpenGL's rows run bottom-up; the region's top row is at bottom + height - 1.
  for (int r = 0; r < h; ++r) {
    const int y_image = (region.bottom + region.height - 1) - (y0 + r);
    const int x_image = x0 - region.left;
    std::memcpy(img.at(x_image, y_image), rows.data() + static_cast<std::size_t>(r) * w * 3,
                static_cast<std::size_t>(w) * 3);
  }
  return img;
}

}  // namespace has::studio
