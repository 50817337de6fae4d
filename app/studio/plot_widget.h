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
  bool dashed = false;  // drawn in dashes of about 6 px (the three-set overlay)
};

struct PlotMarker {
  double x = 0.0, y = 0.0;
  ImU32 colour = IM_COL32(255, 255, 255, 255);
  float radius = 4.0f;
};

struct PlotAxes {
  std::string title;
  std::string x_label;                                         // e.g. "t [s]", at the right end
  std::optional<std::pair<double, double>> x_range, y_range;  // nullopt: fit the data
  // When fitting y: the axis always covers y_include (a signal's physical range, e.g. a
  // valve's [0, 1]) and spans at least y_min_span around the data, so numerical noise
  // of 1e-9 is drawn as the flat line it is, not magnified to the plot's height.
  std::optional<std::pair<double, double>> y_include;
  double y_min_span = 0.0;
  std::optional<double> cursor_x;                              // a vertical line (now)
  // Logarithmic axes: values are drawn at their log10 (a value <= 0 is not drawn),
  // ticks fall on whole decades and are labelled in the data's units (0.01, 1, 100).
  // Ranges, y_include and cursor_x stay in data units; markers are drawn where given
  // (in log10 units on a log axis).
  bool x_log = false, y_log = false;
};

// The axes and series on a linear scale: log axes' values (and ranges) replaced by their
// log10, points with a value <= 0 on a log axis left out. Linear axes are unchanged.
PlotAxes linear_axes(const PlotAxes& axes);
std::vector<PlotSeries> linear_series(const PlotAxes& axes, const std::vector<PlotSeries>& series);

// The y range plot() draws for these series and axes (the data's extent with a margin,
// widened to y_include and y_min_span; never empty).
std::pair<double, double> fitted_y_range(const PlotAxes& axes, const std::vector<PlotSeries>& series,
                                         const std::vector<PlotMarker>& markers = {});

// Reserves `size` at the cursor and draws the plot there.
void plot(const char* id, ImVec2 size, const PlotAxes& axes, const std::vector<PlotSeries>& series,
          const std::vector<PlotMarker>& markers = {});

}  // namespace has::studio
