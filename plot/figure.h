// has::plot: publication-style PNG figures, drawn headlessly.
//
// A Figure is a grid of Panels; each Panel is one 2-D axes box with line
// series, point markers and shaded vertical bands. write_png() validates the
// whole description first and only then renders, so a bad figure never
// produces a file. Rendering needs no display (it draws to memory).
//
// Text (titles, axis and legend labels) is printed literally: characters
// that the renderer would treat as markup ('_', '^', '\', '@', '#', '{', '}')
// are escaped, so "tau_a" prints as "tau_a", not as "tau" with subscript "a".
// Only printable ASCII is supported. A '\n' in a title starts a new line.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace has::plot {

// One polyline through the points (x[i], y[i]), in the given order.
struct Series {
  std::string label;      // legend entry; empty = not listed in the legend
  std::vector<double> x;  // abscissae; must all be finite
  std::vector<double> y;  // ordinates; same length as x, must all be finite
  // Optional MathGL pen, e.g. "r-2" (red, solid, width 2), "b|" (blue dashed).
  // Empty = next colour of the panel's automatic cycle, solid, width 2.
  std::string style;
};

// A single point drawn as a large black 'x' (e.g. the target state).
struct Marker {
  double x = 0.0;     // position in data coordinates; must be finite
  double y = 0.0;
  std::string label;  // legend entry; empty = not listed in the legend
};

// A vertical band over [x_begin, x_end] spanning the whole y range, filled
// light grey beneath the series (e.g. "pneumatic actuator active").
// Parts outside the panel's x range are clipped away.
struct Span {
  double x_begin = 0.0;  // finite, x_begin <= x_end
  double x_end = 0.0;
};

// A closed interval [first, second] of an axis; first < second, both finite.
using Range = std::pair<double, double>;

// One axes box: frame, tick labels, axis labels, title, optional legend.
struct Panel {
  std::string title;    // above the box; empty = none
  std::string x_label;  // under the x tick labels, e.g. "t [s]"; empty = none
  std::string y_label;  // left of the y tick labels, e.g. "theta [rad]"
  std::vector<Series> series;  // drawn in order, later ones on top
  std::vector<Marker> markers; // drawn above all series
  std::vector<Span> shaded;    // drawn beneath the series
  // Axis limits. When absent: the extent of all series points and markers,
  // widened by 5% on each side (spans do not widen it). An axis with no data
  // or zero extent gets a unit-wide interval around its value.
  std::optional<Range> x_range;
  std::optional<Range> y_range;
  // Draw a legend if at least one series or marker has a label. It is put in
  // the inside corner of the box that holds the fewest data points.
  bool legend = true;
};

// A rows x cols grid of equally sized panels under an optional title.
struct Figure {
  int width = 1200;   // image size in pixels, each in [100, 10000]
  int height = 900;
  int rows = 1;       // grid shape, each >= 1
  int cols = 1;
  std::string title;  // above the grid; empty = none
  // Row-major: panels[r * cols + c] is row r (top = 0), column c (left = 0).
  // 1 <= panels.size() <= rows * cols; missing trailing cells stay blank.
  std::vector<Panel> panels;
};

// Renders fig and writes it to path as an 8-bit RGB PNG of exactly
// width x height pixels, replacing any existing file.
//
// Throws std::runtime_error whose message names the path and the cause when
// the figure is invalid (no panels, too many panels for the grid, bad size or
// grid shape, non-finite value, x/y length mismatch, empty series, empty or
// reversed range or span; the message says which panel/series/marker/span,
// counted from 0, and its label) or the file cannot be written. In every
// failure case the file at path is left untouched: the image is written to a
// temporary file in the same directory and renamed over path only when
// complete.
void write_png(const Figure& fig, const std::string& path);

}  // namespace has::plot
