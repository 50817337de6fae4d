#include "app/studio/studio_ui.h"

#include <GL/gl.h>

#include <algorithm>
#include <cstring>
#include <string>

#include <backends/imgui_impl_opengl2.h>

#include "app/studio/imgui_overlay_text.h"
#include "app/studio/key_bindings.h"
#include "app/studio/status_bar.h"

namespace has::studio {

StudioUi::StudioUi(bool offscreen, int width, int height)
    : offscreen_(offscreen), view_(offscreen, width, height) {}

namespace {

ImVec2 min_of(const LayoutRect& r) { return ImVec2(r.x0, r.y0); }
ImVec2 size_of(const LayoutRect& r) { return ImVec2(r.width(), r.height()); }

// The F1 overlay: every key and mouse action, from the one list of key_bindings.h.
void draw_help(const LayoutRect& area, bool* open) {
  const ImVec2 centre((area.x0 + area.x1) * 0.5f, (area.y0 + area.y1) * 0.5f);
  ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize;
  if (ImGui::Begin("Keys and mouse (F1 to close)", open, flags)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      const char* previous = nullptr;
      for (const Binding& b : bindings()) {
        if (previous && std::string(previous) == b.input) continue;
        previous = b.input;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(b.input);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(b.does);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace

PanelRequests StudioUi::draw(StudioSession& session, int fb_width, int fb_height) {
  fb_width_ = fb_width;
  fb_height_ = fb_height;
  ImGuiIO& io = ImGui::GetIO();
  ImGui::NewFrame();
  const float w = io.DisplaySize.x, h = io.DisplaySize.y;
  const float scale_x = w > 0 ? fb_width / w : 1.0f, scale_y = h > 0 ? fb_height / h : 1.0f;
  layout_ = compute_layout(w, h, state_.show_plots, ImGui::GetTextLineHeightWithSpacing(),
                           ImGui::GetStyle().WindowPadding.y);
  if (!state_.show_panel) {
    layout_.view.x0 = layout_.plots.x0 = 0.0f;
    layout_.panel.x1 = 0.0f;
  }
  const LayoutRect& v = layout_.view;
  view_min_ = ImVec2(v.x0, v.y0);
  view_max_ = ImVec2(v.x1, v.y1);
  view_rect_ = {static_cast<int>(v.x0 * scale_x), static_cast<int>((h - v.y1) * scale_y),
                std::max(0, static_cast<int>(v.width() * scale_x)), std::max(0, static_cast<int>(v.height() * scale_y))};

  PanelRequests requests;
  if (state_.show_panel) requests = panel_.draw(session, state_, min_of(layout_.panel), size_of(layout_.panel));
  else state_.layout.clear();
  if (state_.show_plots) plots_.draw(session, min_of(layout_.plots), size_of(layout_.plots));
  draw_status_bar(session, state_, min_of(layout_.status), size_of(layout_.status));
  if (session.paused) {
    // The view says so too, where the eye is.
    const char* text = "PAUSED (space)";
    const ImVec2 size = ImGui::CalcTextSize(text);
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const ImVec2 at(v.x1 - size.x - 12.0f, v.y0 + 8.0f);
    dl->AddRectFilled(ImVec2(at.x - 6, at.y - 3), ImVec2(at.x + size.x + 6, at.y + size.y + 3), IM_COL32(20, 22, 28, 210), 3.0f);
    dl->AddText(at, IM_COL32(255, 255, 255, 255), text);
  }
  if (state_.show_help) draw_help(layout_.view, &state_.show_help);
  if (state_.reset_camera) {
    view_.reset_camera();
    state_.reset_camera = false;
  }
  state_.selected = view_.selected_name();
  state_.camera_name = view_.camera_name();

  // The view first: its overlay's text goes into this frame's ImGui draw data.
  view_.sync(session);
  view_.bind_framebuffer();
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb_width, fb_height);
  // The fixed windows draw no background: this is it (fixed_window.h).
  const ImVec4 window = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  glClearColor(window.x, window.y, window.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ImGuiOverlayText overlay_text(fb_height, scale_x, scale_y);
  view_.render(session, view_rect_, state_.view, &overlay_text);
  ImGui::Render();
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
