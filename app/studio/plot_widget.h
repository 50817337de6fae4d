// A small line-plot widget drawn with ImGui's draw list: several series on shared axes,
// a grid with tick labels, a legend, optional markers. ImGui::PlotLines draws one series
// without axes; the studio's figures need a plan and an executed run on one set of axes.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <imgui.h>

namespace has::studio {

struct PlotSeries {
  std::string label;   // in the legend; empty: not listed
  std::vector<double> x, y;
  ImU32 colour = IM_COL32(255, 255, 255, 255);
  float thickness = 1.5f;
};

struct PlotMarker {
  double x = 0.0, y = 0.0;
  ImU32 colour = IM_COL32(255, 255, 255, 255);
  float radius = 4.0f;
};

struct PlotAxes {
  std::string title;
  std::optional<std::pair<double, double>> x_range, y_range;  // nullopt: fit the data
  std::optional<double> cursor_x;                              // a vertical line (now)
};

// Reserves `size` at the cursor and draws the plot there.
void plot(const char* id, ImVec2 size, const PlotAxes& axes, const std::vector<PlotSeries>& series,
          const std::vector<PlotMarker>& markers = {});

}  // namespace has::studio
