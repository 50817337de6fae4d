// has::plot: publication-style PNG figures, drawn headlessly.
//
// A Figure is a grid of Panels; each Panel is one 2-D axes box with line
// series, point markers and shaded vertical bands, tick labels, axis labels,
// a title and a legend. write_png() checks the whole description first and
// only then renders, so an invalid figure never produces a file. Rendering
// happens in memory (MathGL); no display or window system is used.
//
// Text (titles, axis and legend labels) is printed literally, on one line:
// characters the renderer would treat as markup ('_', '^', '\', '@', '#',
// '{', '}') are escaped, so "tau_a" prints as "tau_a", not as "tau" with a
// subscript "a". Only ASCII is supported.
//
// Sizes of text, margins and lines grow with the image (so a larger image
// looks like an enlarged smaller one, as printing at a higher DPI needs)
// and shrink for dense grids. The default 1200 x 900 suits up to about
// 2 x 2 panels, or 5 stacked rows of one column; repeating titles and
// x labels on every row of a stack costs each frame about 5 text heights.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace has::plot {

// One polyline through the points (x[i], y[i]), in the given order.
struct Series {
  std::string label;      // legend entry; empty = not listed in the legend
  std::vector<double> x;  // abscissae; not empty (one point draws nothing), finite
  std::vector<double> y;  // ordinates; same length as x, all finite
  // Optional MathGL pen: colour, dashes, width digit, e.g. "r-3" (red,
  // solid, width 3), "b|" (blue, long dashes), "{x0072B2};" (hex colour,
  // short dashes). The width digit 1-9 (default 2) is nominal: width 2 is
  // about 2.5 px at the default image size in any panel, scaling with the
  // image like the text. Empty = the next colour of a colour-blind-safe
  // cycle (blue, vermillion, green, purple, sky blue, orange, black), solid,
  // width 2.
  std::string style;
  // Draw each point as a filled square (a scatter plot) instead of a polyline; one
  // point is then enough. The style is then only a colour ("{x0072B2}", "r").
  bool points = false;
};

// A single point, drawn as a large black 'x' above all series (e.g. the
// target state). Markers widen the automatic ranges like series points.
struct Marker {
  double x = 0.0;     // position in data coordinates; must be finite
  double y = 0.0;
  std::string label;  // legend entry; empty = not listed in the legend
};

// A vertical band over [x_begin, x_end] spanning the whole y range, filled
// light grey beneath the series (e.g. "pneumatic actuator active"). The
// part outside the panel's x range is clipped away.
struct Span {
  double x_begin = 0.0;  // both finite, x_begin <= x_end (equal = invisible)
  double x_end = 0.0;
};

// A filled rectangle [x_begin, x_end] x [y_begin, y_end] beneath the series, in
// a colour the caller chose (a MathGL colour such as "{x440154}"): the cells of a
// heat map. Cells widen the automatic ranges like series points.
struct Cell {
  double x_begin = 0.0, x_end = 0.0;  // finite, begin <= end
  double y_begin = 0.0, y_end = 0.0;
  std::string colour;                 // not empty
};

// A closed interval [first, second] of an axis; finite, first < second.
using Range = std::pair<double, double>;

// One axes box: frame, ticks with labels, axis labels, title, legend.
struct Panel {
  std::string title;    // above the frame; empty = none (and less margin)
  std::string x_label;  // under the x tick labels, e.g. "t [s]"; empty = none
  std::string y_label;  // left of the y tick labels, reading upwards
  std::vector<Series> series;  // drawn in order, later ones on top
  std::vector<Marker> markers; // drawn above all series
  std::vector<Span> shaded;    // drawn beneath the series
  std::vector<Cell> cells;     // drawn beneath the series, above the spans
  // Axis limits. When absent: the extent of all series points and markers,
  // widened by 5% on each side (spans do not widen it); an axis whose data
  // have zero extent gets +-max(0.5, 10% of the value), one with no data at
  // all [0, 1]. Ticks are at multiples of 1, 2, 2.5 or 5 times a power of
  // ten, as many as fit (at most 8 intervals).
  std::optional<Range> x_range;
  std::optional<Range> y_range;
  // Draw a legend if at least one series or marker has a label. It goes in
  // the inside corner of the frame that holds the fewest data points
  // (top-right on ties).
  bool legend = true;
};

// A rows x cols grid of equally sized cells under an optional title. Frames
// in one column share their left edge, so stacked panels line up.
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
// Throws std::runtime_error, whose message names the path, when:
//  - the figure is invalid: no panels, more panels than cells, bad image
//    size or grid shape, a non-finite value, x/y length mismatch, an empty
//    series, an empty/reversed range or span. The message names the element
//    by index (from 0) and label, e.g.
//    `panel 1 ("omega"), series 2 ("set C"): y[17] is not finite`;
//  - the file cannot be written (missing or unwritable directory, a
//    directory in the way, ...): the message gives the system's reason.
// In every failure case the file at path is left as it was: the image goes
// to a temporary file beside it ("<path>.tmp-<pid>-<n>", removed on error)
// that is renamed over path only once it is a complete PNG.
//
// Safe to call from several threads: calls are serialised, as MathGL does
// not document its own thread safety.
void write_png(const Figure& fig, const std::string& path);

}  // namespace has::plot
