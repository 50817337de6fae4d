#include "render/overlay_text.h"

#include <algorithm>

namespace has {

int MujocoOverlayText::width(const std::string& s) const {
  int w = 0;
  for (const unsigned char c : s)
    if (c < 127) w += con_.charWidth[c];
  return w;
}

// mjr_label centres the text in its rectangle: give it one exactly the text's size.
void MujocoOverlayText::text(int x, int y, const std::string& s, const float rgb[3]) {
  const mjrRect r{x, y, std::max(1, width(s)), con_.charHeight};
  mjr_label(r, mjFONT_NORMAL, s.c_str(), 0, 0, 0, 0, rgb[0], rgb[1], rgb[2], &con_);
}

void MujocoOverlayText::block(int grid, const mjrRect& rect, const std::string& labels,
                              const std::string& values) {
  mjr_overlay(mjFONT_NORMAL, grid, rect, labels.c_str(), values.empty() ? nullptr : values.c_str(), &con_);
}

}  // namespace has
