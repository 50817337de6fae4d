#include "app/studio/imgui_overlay_text.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace has::studio {
namespace {

constexpr float kLabelGrey = 0.80f;

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t end; (end = s.find('\n', start)) != std::string::npos; start = end + 1)
    out.push_back(s.substr(start, end - start));
  out.push_back(s.substr(start));
  return out;
}

ImU32 colour(const float rgb[3], float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(rgb[0], rgb[1], rgb[2], alpha));
}

}  // namespace

ImGuiOverlayText::ImGuiOverlayText(int fb_height, float scale_x, float scale_y)
    : fb_height_(static_cast<float>(fb_height)), scale_x_(scale_x), scale_y_(scale_y) {}

int ImGuiOverlayText::width(const std::string& s) const {
  return static_cast<int>(std::ceil(ImGui::CalcTextSize(s.c_str()).x * scale_x_));
}

int ImGuiOverlayText::line_height() const {
  return static_cast<int>(std::ceil(ImGui::GetFontSize() * scale_y_));
}

void ImGuiOverlayText::text(int x, int y, const std::string& s, const float rgb[3]) {
  const ImVec2 top_left(static_cast<float>(x) / scale_x_,
                        (fb_height_ - static_cast<float>(y + line_height())) / scale_y_);
  ImGui::GetBackgroundDrawList()->AddText(top_left, colour(rgb), s.c_str());
}

void ImGuiOverlayText::block(int grid, const mjrRect& rect, const std::string& labels,
                             const std::string& values) {
  const std::vector<std::string> left = lines_of(labels);
  const std::vector<std::string> right = values.empty() ? std::vector<std::string>{} : lines_of(values);
  int left_w = 0, right_w = 0;
  for (const std::string& s : left) left_w = std::max(left_w, width(s));
  for (const std::string& s : right) right_w = std::max(right_w, width(s));
  const int row = line_height() + kOverlayPad / 2;
  const int rows = static_cast<int>(std::max(left.size(), right.size()));
  const int box_w = left_w + 2 * kOverlayPad + (right.empty() ? 0 : right_w + 2 * kOverlayPad);
  const int box_h = rows * row + 2 * kOverlayPad;
  const int box_left = grid == mjGRID_TOPRIGHT ? rect.left + rect.width - box_w : rect.left;
  const int box_top = rect.bottom + rect.height;  // framebuffer y of the box's top edge
  const ImVec2 min(static_cast<float>(box_left) / scale_x_, (fb_height_ - static_cast<float>(box_top)) / scale_y_);
  const ImVec2 max(static_cast<float>(box_left + box_w) / scale_x_,
                   (fb_height_ - static_cast<float>(box_top - box_h)) / scale_y_);
  ImGui::GetBackgroundDrawList()->AddRectFilled(min, max, IM_COL32(0, 0, 0, 115));
  const float grey[3] = {kLabelGrey, kLabelGrey, kLabelGrey}, white[3] = {1.0f, 1.0f, 1.0f};
  for (int i = 0; i < rows; ++i) {
    const int baseline = box_top - kOverlayPad - (i + 1) * row + kOverlayPad / 2;
    if (i < static_cast<int>(left.size())) text(box_left + kOverlayPad, baseline, left[i], right.empty() ? white : grey);
    if (i < static_cast<int>(right.size())) text(box_left + left_w + 3 * kOverlayPad, baseline, right[i], white);
  }
}

}  // namespace has::studio
