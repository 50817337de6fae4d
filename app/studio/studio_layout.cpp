#include "app/studio/studio_layout.h"

#include <algorithm>
#include <cmath>

namespace has::studio {

StudioLayout compute_layout(float width, float height, bool show_plots, float line_height,
                            float padding) {
  StudioLayout l;
  const float status_h = kStatusLines * line_height + 2.0f * padding;
  const float body_h = std::max(0.0f, height - status_h);
  // The panel needs about 45 characters on a line (the plan's readouts); in font units,
  // so a larger font (HiDPI) widens it: 340 to 425 px at 1x, 30 % of the window between.
  const float em = line_height;
  const float panel_w = std::round(std::min(std::clamp(0.3f * width, 20.0f * em, 25.0f * em), 0.45f * width));
  // The plots: two rows of figures with titles and tick labels need about 11 lines.
  const float plots_h =
      show_plots ? std::round(std::min(std::clamp(0.34f * body_h, 11.0f * em, 19.0f * em), 0.5f * body_h)) : 0.0f;
  l.status = {0.0f, body_h, width, height};
  l.panel = {0.0f, 0.0f, panel_w, body_h};
  l.plots = {panel_w, body_h - plots_h, width, body_h};
  l.view = {panel_w, 0.0f, width, body_h - plots_h};
  return l;
}

}  // namespace has::studio
