#include "plot/figure.h"

#include <mgl2/mgl.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace has::plot {
namespace {

// ---------------------------------------------------------------- errors ---

[[noreturn]] void fail(const std::string& path, const std::string& cause) {
  throw std::runtime_error("has::plot::write_png(\"" + path + "\"): " + cause);
}

// "panel 2 (\"omega\")": index first so an unnamed element is still findable.
std::string name(const char* kind, std::size_t index, const std::string& label) {
  std::string s = std::string(kind) + " " + std::to_string(index);
  return label.empty() ? s : s + " (\"" + label + "\")";
}

// ------------------------------------------------------------ validation ---

// All checks run before anything is drawn or written, so an invalid figure
// never touches the file system.
void check_range(const std::string& path, const std::string& where, const char* axis,
                 const std::optional<Range>& r) {
  if (!r) return;
  if (!std::isfinite(r->first) || !std::isfinite(r->second))
    fail(path, where + ": " + axis + " is not finite");
  if (!(r->first < r->second))
    fail(path, where + ": " + axis + " is empty or reversed (" + std::to_string(r->first) +
                   " >= " + std::to_string(r->second) + ")");
}

void check_values(const std::string& path, const std::string& where, const char* what,
                  const std::vector<double>& v) {
  const auto bad = std::find_if(v.begin(), v.end(), [](double d) { return !std::isfinite(d); });
  if (bad != v.end())
    fail(path, where + ": " + what + "[" + std::to_string(bad - v.begin()) + "] is not finite");
}

void check_series(const std::string& path, const std::string& panel, std::size_t i,
                  const Series& s) {
  const std::string where = panel + ", " + name("series", i, s.label);
  if (s.x.size() != s.y.size())
    fail(path, where + ": x has " + std::to_string(s.x.size()) + " points but y has " +
                   std::to_string(s.y.size()));
  if (s.x.empty()) fail(path, where + ": has no points");
  check_values(path, where, "x", s.x);
  check_values(path, where, "y", s.y);
}

void check_panel(const std::string& path, std::size_t index, const Panel& p) {
  const std::string where = name("panel", index, p.title);
  for (std::size_t i = 0; i < p.series.size(); ++i) check_series(path, where, i, p.series[i]);
  for (std::size_t i = 0; i < p.markers.size(); ++i) {
    const Marker& m = p.markers[i];
    if (!std::isfinite(m.x) || !std::isfinite(m.y))
      fail(path, where + ", " + name("marker", i, m.label) + ": position is not finite");
  }
  for (std::size_t i = 0; i < p.shaded.size(); ++i) {
    const Span& s = p.shaded[i];
    const std::string span = where + ", " + name("span", i, "");
    if (!std::isfinite(s.x_begin) || !std::isfinite(s.x_end))
      fail(path, span + ": bounds are not finite");
    if (s.x_begin > s.x_end) fail(path, span + ": x_begin > x_end");
  }
  for (std::size_t i = 0; i < p.cells.size(); ++i) {
    const Cell& c = p.cells[i];
    const std::string cell = where + ", " + name("cell", i, "");
    if (!std::isfinite(c.x_begin) || !std::isfinite(c.x_end) || !std::isfinite(c.y_begin) || !std::isfinite(c.y_end))
      fail(path, cell + ": bounds are not finite");
    if (c.x_begin > c.x_end || c.y_begin > c.y_end) fail(path, cell + ": begin > end");
    if (c.colour.empty()) fail(path, cell + ": no colour");
  }
  check_range(path, where, "x_range", p.x_range);
  check_range(path, where, "y_range", p.y_range);
}

void check_figure(const Figure& fig, const std::string& path) {
  if (path.empty()) fail(path, "empty path");
  // The upper bound keeps a typo from allocating gigabytes of canvas.
  if (fig.width < 100 || fig.height < 100 || fig.width > 10000 || fig.height > 10000)
    fail(path, "image size " + std::to_string(fig.width) + "x" + std::to_string(fig.height) +
                   " is outside [100, 10000]");
  if (fig.rows < 1 || fig.cols < 1)
    fail(path, "grid " + std::to_string(fig.rows) + "x" + std::to_string(fig.cols) +
                   " needs at least one row and one column");
  if (fig.panels.empty()) fail(path, "figure has no panels");
  const std::size_t cells = static_cast<std::size_t>(fig.rows) * static_cast<std::size_t>(fig.cols);
  if (fig.panels.size() > cells)
    fail(path, std::to_string(fig.panels.size()) + " panels do not fit a " +
                   std::to_string(fig.rows) + "x" + std::to_string(fig.cols) + " grid");
  for (std::size_t i = 0; i < fig.panels.size(); ++i) check_panel(path, i, fig.panels[i]);
}

// ---------------------------------------------------------------- ranges ---

// Padding the data extent keeps lines off the frame, where they would hide.
Range padded(double lo, double hi) {
  if (lo > hi) return {0.0, 1.0};  // no data at all
  if (lo == hi) {
    const double half = std::max(0.5, std::abs(lo) * 0.1);
    return {lo - half, hi + half};
  }
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

// Extent of one coordinate over all series points and markers.
Range data_extent(const Panel& p, bool want_x) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  auto take = [&](double v) { lo = std::min(lo, v); hi = std::max(hi, v); };
  for (const Series& s : p.series)
    for (double v : want_x ? s.x : s.y) take(v);
  for (const Marker& m : p.markers) take(want_x ? m.x : m.y);
  for (const Cell& c : p.cells) take(want_x ? c.x_begin : c.y_begin), take(want_x ? c.x_end : c.y_end);
  return {lo, hi};
}

Range axis_range(const Panel& p, bool want_x) {
  const auto& fixed = want_x ? p.x_range : p.y_range;
  if (fixed) return *fixed;
  const Range e = data_extent(p, want_x);
  return padded(e.first, e.second);
}

// ----------------------------------------------------------------- ticks ---

// A 1-2-2.5-5 tick step giving at most max_ticks (and never more than
// kMaxTicks) intervals over span. MathGL's own choice depends only on the
// range, which crowds flat stacked panels; 2.5 avoids the jump from 2 to 5
// leaving a single tick.
constexpr double kMaxTicks = 8.0;

double nice_step(double span, double max_ticks) {
  const double raw = span / std::clamp(max_ticks, 1.0, kMaxTicks);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * decade >= raw * (1.0 - 1e-9)) return m * decade;
  return 10.0 * decade;
}

// Multiples of step inside r (snapped so that 0 does not print as "-0").
std::vector<double> tick_values(const Range& r, double step) {
  std::vector<double> v;
  const double slack = 1e-9 * step;
  for (double k = std::ceil((r.first - slack) / step); k * step <= r.second + slack; k += 1.0)
    v.push_back(std::abs(k) < 0.5 ? 0.0 : k * step);
  return v;
}

int decade_of(double v) { return static_cast<int>(std::floor(std::log10(std::abs(v)) + 1e-9)); }

// Decimal places that print every multiple of step exactly (0.25 -> 2).
int places_for(double step) {
  int places = std::max(0, -decade_of(step));
  auto scaled = [&] { return step * std::pow(10.0, places); };
  while (places < 12 && std::abs(scaled() - std::round(scaled())) > 1e-6) ++places;
  return places;
}

// "7.5e-5", "1e5": as many significant digits as the labels of one axis
// need to differ, no trailing zeros.
std::string scientific_label(double v, int significant) {
  if (v == 0.0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", std::clamp(significant, 1, 15) - 1, v);  // "-7.50e-05"
  const std::string s = buf;
  const std::size_t e = s.find('e');
  std::string mantissa = s.substr(0, e);
  if (mantissa.find('.') != std::string::npos) {
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  return mantissa + "e" + std::to_string(std::stoi(s.substr(e + 1)));
}

// Tick positions and their labels. Labels are plain decimals sharing one
// number of places ("0.0 0.5 1.0"), or scientific when those would get long.
// MathGL's own labels would switch to a shared "x10^n" factor printed above
// the frame, where it collides with titles.
struct Ticks {
  std::vector<double> values;
  std::vector<std::string> labels;
};

Ticks make_ticks(const Range& r, double length_px, double gap_px) {
  const double step = nice_step(r.second - r.first, length_px / gap_px);
  const double largest = std::max(std::abs(r.first), std::abs(r.second));
  const bool scientific = largest >= 1e5 || step < 1e-3;
  const int places = places_for(step);
  const int significant = decade_of(largest) + places + 1;  // digits down to the step's last
  Ticks t{tick_values(r, step), {}};
  for (double v : t.values) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", places, v);
    t.labels.push_back(scientific ? scientific_label(v, significant) : buf);
  }
  return t;
}

// Width of the widest label in text units, from glyph widths measured on
// MathGL's default font (digits and 'e' 0.74, '.' 0.35, minus 0.85),
// rounded up a little.
double widest_label(const Ticks& t) {
  double widest = 0.0;
  for (const std::string& l : t.labels) {
    double w = 0.0;
    for (char c : l) w += c == '.' ? 0.4 : c == '-' ? 0.9 : 0.76;
    widest = std::max(widest, w);
  }
  return widest;
}

// ---------------------------------------------------------------- layout ---

// Everything is sized in "text units" u (the height of a capital letter, in
// pixels) so margins grow with the text. u grows with the image, so a larger
// image looks like an enlarged smaller one (what print at a higher DPI
// needs), and shrinks for dense grids, whose cells would otherwise be all
// margin. 1200 x 900 with one panel gives u = 14 px.
double text_unit(const Figure& fig) {
  const double w = fig.width, h = fig.height;
  return std::min({std::sqrt(w * h) / 74.0, h / fig.rows / 12.0, w / fig.cols / 18.0});
}

// Pixel rectangle, origin at the top-left corner of the image.
struct Box {
  double left, top, right, bottom;
};

double shorter_side(const Box& b) { return std::min(b.right - b.left, b.bottom - b.top); }

double title_band(const Figure& fig) {
  return text_unit(fig) * (fig.title.empty() ? 0.5 : 3.6);
}

std::size_t column_of(const Figure& fig, std::size_t index) {
  return index % static_cast<std::size_t>(fig.cols);
}

Box cell_box(const Figure& fig, std::size_t index) {
  const double band = title_band(fig);
  const double w = double(fig.width) / fig.cols;
  const double h = (fig.height - band) / fig.rows;
  const double r = double(index / static_cast<std::size_t>(fig.cols));
  const double c = double(column_of(fig, index));
  return {c * w, band + r * h, (c + 1) * w, band + (r + 1) * h};
}

// Positions around the axes frame, in text units.
constexpr double kTickGap = 0.8;      // frame to y tick labels (MathGL's offset)
constexpr double kYLabelGap = 0.9;    // y tick labels to the centre of the y label
constexpr double kXTickRoom = 2.2;    // x tick labels, under the frame
constexpr double kXLabelAt = 3.2;     // centre of the x label, under the frame
constexpr double kTitleAt = 1.3;      // centre of the panel title, over the frame
constexpr double kLegendInset = 0.6;  // legend box to frame
constexpr double kXTickGap = 6.0;     // least distance between x ticks
constexpr double kYTickGap = 2.4;     // least distance between y ticks

// The axes frame inside a cell, leaving room for tick labels (y_room text
// units), axis labels and the title; never thinner than a quarter of the
// cell, so a crowded grid degrades into overlapping text, not an inverted box.
Box frame_box(const Figure& fig, const Panel& p, const Box& cell, double y_room) {
  const double u = text_unit(fig);
  const double left = u * (y_room + (p.y_label.empty() ? 0.6 : kYLabelGap + 1.0));
  const double bottom = u * (p.x_label.empty() ? kXTickRoom : kXLabelAt + 1.2);
  const double top = u * (p.title.empty() ? 1.0 : kTitleAt + 1.3);
  const double right = u * 1.6;
  Box b{cell.left + left, cell.top + top, cell.right - right, cell.bottom - bottom};
  const double min_w = 0.25 * (cell.right - cell.left);
  const double min_h = 0.25 * (cell.bottom - cell.top);
  if (b.right - b.left < min_w) b.right = b.left + min_w;
  if (b.bottom - b.top < min_h) b.top = b.bottom - min_h;
  return b;
}

// Where and what one panel draws.
struct Layout {
  Box frame;
  Range x, y;
  Ticks x_ticks, y_ticks;
  double y_room;  // text units between frame and y label reserved for tick labels
};

// The y tick labels decide the left margin, and all panels of a column get
// the widest one so that stacked frames line up. Frame heights (and so the
// y ticks) do not depend on the left margin, which breaks the circularity.
std::vector<Layout> plan(const Figure& fig) {
  const double u = text_unit(fig);
  std::vector<Layout> out;
  std::vector<double> room(static_cast<std::size_t>(fig.cols), 0.0);
  for (std::size_t i = 0; i < fig.panels.size(); ++i) {
    const Panel& p = fig.panels[i];
    const Box probe = frame_box(fig, p, cell_box(fig, i), 0.0);
    Layout l{probe, axis_range(p, true), axis_range(p, false), {}, {}, 0.0};
    l.y_ticks = make_ticks(l.y, probe.bottom - probe.top, kYTickGap * u);
    double& r = room[column_of(fig, i)];
    r = std::max(r, kTickGap + std::max(1.5, widest_label(l.y_ticks)));
    out.push_back(std::move(l));
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    Layout& l = out[i];
    l.y_room = room[column_of(fig, i)];
    l.frame = frame_box(fig, fig.panels[i], cell_box(fig, i), l.y_room);
    l.x_ticks = make_ticks(l.x, l.frame.right - l.frame.left, kXTickGap * u);
  }
  return out;
}

// Depths: MathGL composites by z, not by drawing order, and its z axis
// points at the viewer, so bands sit at the back and marks in front.
constexpr double kZBack = -1.0, kZLines = 0.0, kZFront = 0.5;

// Makes subsequent drawing map the data ranges exactly onto box, with text
// of cap height text_scale * u pixels.
void enter_box(mglGraph& gr, const Figure& fig, const Box& b, const Range& xr, const Range& yr,
               double text_scale = 1.0) {
  const double w = fig.width, h = fig.height;
  // MathGL shrinks every inplot by a "plot factor" (1.55) to leave room for
  // rotation; 1 must be set after InPlot. Before it, the automatic factor (0)
  // must be restored: after a fixed factor, Legend() in the next inplot
  // silently draws nothing (MathGL 8.0.1).
  gr.SetPlotFactor(0.0);
  gr.InPlot(b.left / w, b.right / w, 1.0 - b.bottom / h, 1.0 - b.top / h, false);
  gr.SetPlotFactor(1.0);
  // MathGL scales text with min(inplot width, inplot height) in pixels:
  // font size 1 has a cap height of that / 78.3. Undo that so text has the
  // same size in every panel, however flat.
  gr.SetFontSize(78.3 * text_scale * text_unit(fig) / shorter_side(b));
  gr.SetRanges(xr.first, xr.second, yr.first, yr.second, kZBack, kZFront);
  gr.SetOrigin(xr.first, yr.first, kZBack);
}

// ------------------------------------------------------------------ text ---

// MathGL parses TeX-like markup in every string; a backslash makes the
// next character literal, so "tau_a" prints as written.
std::string literal(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (std::string_view("\\_^@#{}").find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

// Text centred on pixel (x, y) of the image, optionally reading upwards.
// Drawn in a whole-image inplot so that placement is in plain pixels,
// independent of any panel's data ranges.
void put_text(mglGraph& gr, const Figure& fig, double x, double y, const std::string& text,
              double scale, bool vertical = false) {
  const Box image{0.0, 0.0, double(fig.width), double(fig.height)};
  enter_box(gr, fig, image, {0.0, double(fig.width)}, {0.0, double(fig.height)}, scale);
  const mglPoint at(x, fig.height - y, kZFront);
  const std::string s = literal(text);
  gr.SetRotatedText(true);  // or the direction below is ignored
  if (vertical)
    gr.Puts(at, mglPoint(x, fig.height - y + 1.0, kZFront), s.c_str(), "k:CV");
  else
    gr.Puts(at, s.c_str(), "k:CV");
}

// --------------------------------------------------------------- drawing ---

// A colour-blind-friendly cycle (Okabe-Ito, minus yellow which is invisible
// on white), solid lines.
constexpr std::array<const char*, 7> kCycle = {"{x0072B2}", "{xD55E00}", "{x009E73}",
                                               "{xCC79A7}", "{x56B4E9}", "{xE69F00}", "k"};

// MathGL pen widths are integers whose pixel width grows with the inplot's
// shorter side: about 1 + (digit - 1) * side / 450 px for sides of 300 px
// and more; flatter inplots cap strokes at ~3 px (measured, 8.0.1). Lines
// are therefore drawn in a "pen box" (see pen_box) whose shorter side is at
// least kPenSide, and series widths are nominal (1-9, default 2), converted
// to the digit that gives kStrokePerWidth text units per width step, so a
// width looks the same in a big single panel and a flat stacked one.
constexpr double kPenSide = 450.0;
constexpr double kStrokePerWidth = 0.09;
constexpr int kDefaultWidth = 2;

char width_digit(const Figure& fig, double side, int nominal = kDefaultWidth) {
  const double px = kStrokePerWidth * nominal * text_unit(fig);
  const double digit = 1.0 + std::ceil((px - 1.0) * kPenSide / side);
  return static_cast<char>('0' + std::clamp(static_cast<int>(digit), 1, 9));
}

// A MathGL pen for a series: its own style with the width digit (outside
// "{...}" colour specs) replaced by the scaled one, or else the next colour
// of the cycle, solid.
std::string pen(const Figure& fig, const Series& s, std::size_t i, double side) {
  if (s.style.empty()) return std::string(kCycle[i % kCycle.size()]) + "-" + width_digit(fig, side);
  std::string out;
  int nominal = kDefaultWidth;
  bool in_braces = false;
  for (char c : s.style) {
    in_braces = c == '{' ? true : c == '}' ? false : in_braces;
    if (!in_braces && c >= '0' && c <= '9') nominal = std::max(1, c - '0');
    else out += c;
  }
  return out + width_digit(fig, side, nominal);
}

constexpr const char* kShade = "{xD9D9D9}";

// Legend sample of a marker: no line (" "), a large 'x'.
constexpr const char* kMarkerSample = "k 4x";
constexpr double kMarkerHalf = 0.8;  // half the size of a marker, text units

// The frame with its shorter side stretched (about its centre) to
// kPenSide or the longer side, whichever is smaller, and the data ranges
// stretched alike, so data coordinates land on the same pixels as in the
// frame. MathGL then only clips at the pen box; clip_polyline clips to
// the frame.
struct PenBox {
  Box box;
  Range x, y;
};

PenBox pen_box(const Box& f, const Range& xr, const Range& yr) {
  const double w = f.right - f.left, h = f.bottom - f.top;
  const double side = std::max(std::min(w, h), std::min(std::max(w, h), kPenSide));
  const double sx = std::max(1.0, side / w), sy = std::max(1.0, side / h);
  auto grow = [](double a, double b, double s) {
    const double c = 0.5 * (a + b), half = 0.5 * (b - a) * s;
    return Range{c - half, c + half};
  };
  const Range bx = grow(f.left, f.right, sx), by = grow(f.top, f.bottom, sy);
  return {{bx.first, by.first, bx.second, by.second},
          grow(xr.first, xr.second, sx), grow(yr.first, yr.second, sy)};
}

// Liang-Barsky: narrows [t0, t1] to where p * t <= q; false once empty.
bool clip_edge(double p, double q, double& t0, double& t1) {
  if (p == 0.0) return q >= 0.0;
  const double r = q / p;
  if (p < 0.0) t0 = std::max(t0, r);
  else t1 = std::min(t1, r);
  return t0 <= t1;
}

// The parts of the polyline inside xr x yr as one array pair, pieces
// separated by NaN, where MathGL leaves a gap.
std::pair<std::vector<double>, std::vector<double>> clip_polyline(const Series& s, const Range& xr,
                                                                  const Range& yr) {
  const double gap = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> x, y;
  bool joined = false;  // the last point pushed is where the next segment starts
  for (std::size_t i = 0; i + 1 < s.x.size(); ++i) {
    const double x0 = s.x[i], y0 = s.y[i], dx = s.x[i + 1] - x0, dy = s.y[i + 1] - y0;
    double t0 = 0.0, t1 = 1.0;
    const bool inside = clip_edge(-dx, x0 - xr.first, t0, t1) && clip_edge(dx, xr.second - x0, t0, t1) &&
                        clip_edge(-dy, y0 - yr.first, t0, t1) && clip_edge(dy, yr.second - y0, t0, t1);
    if (!inside) { joined = false; continue; }
    if (!joined || t0 > 0.0) {
      if (!x.empty()) x.push_back(gap), y.push_back(gap);
      x.push_back(x0 + t0 * dx), y.push_back(y0 + t0 * dy);
    }
    x.push_back(x0 + t1 * dx), y.push_back(y0 + t1 * dy);
    joined = t1 >= 1.0;
  }
  return {std::move(x), std::move(y)};
}

void draw_spans(mglGraph& gr, const Panel& p, const Range& xr, const Range& yr) {
  for (const Span& s : p.shaded) {
    const double a = std::max(s.x_begin, xr.first), b = std::min(s.x_end, xr.second);
    if (!(a < b)) continue;  // outside the visible range or zero width
    const double z = kZBack;
    gr.Face(mglPoint(a, yr.first, z), mglPoint(b, yr.first, z), mglPoint(a, yr.second, z),
            mglPoint(b, yr.second, z), kShade);
  }
}

void draw_cells(mglGraph& gr, const Panel& p, const Range& xr, const Range& yr) {
  for (const Cell& c : p.cells) {
    const double x0 = std::max(c.x_begin, xr.first), x1 = std::min(c.x_end, xr.second);
    const double y0 = std::max(c.y_begin, yr.first), y1 = std::min(c.y_end, yr.second);
    if (!(x0 < x1) || !(y0 < y1)) continue;  // outside the visible range or empty
    const double z = 0.5 * (kZBack + kZLines);
    gr.Face(mglPoint(x0, y0, z), mglPoint(x1, y0, z), mglPoint(x0, y1, z), mglPoint(x1, y1, z), c.colour.c_str());
  }
}

// A point series: a filled square of half a marker's size at each point inside.
void draw_points(mglGraph& gr, const Figure& fig, const Series& s, std::size_t i, const Layout& l, double depth) {
  const double half = 0.5 * kMarkerHalf * text_unit(fig);
  const double dx = half * (l.x.second - l.x.first) / (l.frame.right - l.frame.left);
  const double dy = half * (l.y.second - l.y.first) / (l.frame.bottom - l.frame.top);
  const std::string colour = s.style.empty() ? kCycle[i % kCycle.size()] : s.style;
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    const double x = s.x[k], y = s.y[k];
    if (x < l.x.first || x > l.x.second || y < l.y.first || y > l.y.second) continue;
    gr.Face(mglPoint(x - dx, y - dy, depth), mglPoint(x + dx, y - dy, depth), mglPoint(x - dx, y + dy, depth),
            mglPoint(x + dx, y + dy, depth), colour.c_str());
  }
}

void draw_series(mglGraph& gr, const Figure& fig, const Panel& p, const Layout& l) {
  const double side = shorter_side(pen_box(l.frame, l.x, l.y).box);
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    if (p.series[i].points) {
      draw_points(gr, fig, p.series[i], i, l, kZLines + (kZFront - kZLines) * double(i) / double(p.series.size()));
      continue;
    }
    auto [x, y] = clip_polyline(p.series[i], l.x, l.y);
    if (x.empty()) continue;
    // Equal depths would leave the stacking order to MathGL; spreading the
    // series over [kZLines, kZFront) puts later ones on top.
    const double depth = kZLines + (kZFront - kZLines) * double(i) / double(p.series.size());
    const mglData mx(x), my(y), mz(std::vector<double>(x.size(), depth));
    gr.Plot(mx, my, mz, pen(fig, p.series[i], i, side).c_str());
  }
}

// Two strokes, because MathGL marks are always 1 px thin. Markers outside
// the frame are left out (the pen box would not clip them).
void draw_markers(mglGraph& gr, const Figure& fig, const Panel& p, const Layout& l) {
  const double half = kMarkerHalf * text_unit(fig);
  const double dx = half * (l.x.second - l.x.first) / (l.frame.right - l.frame.left);
  const double dy = half * (l.y.second - l.y.first) / (l.frame.bottom - l.frame.top);
  const char width = width_digit(fig, shorter_side(pen_box(l.frame, l.x, l.y).box));
  const std::string style = std::string("k-") + width;
  for (const Marker& m : p.markers) {
    if (m.x < l.x.first || m.x > l.x.second || m.y < l.y.first || m.y > l.y.second) continue;
    gr.Line(mglPoint(m.x - dx, m.y - dy, kZFront), mglPoint(m.x + dx, m.y + dy, kZFront), style.c_str());
    gr.Line(mglPoint(m.x - dx, m.y + dy, kZFront), mglPoint(m.x + dx, m.y - dy, kZFront), style.c_str());
  }
}

// Legend corners as MathGL numbers them: bit 0 = right, bit 1 = top.
// The legend goes where it hides the fewest data points; ties prefer the
// top-right, the conventional place.
int legend_corner(const Panel& p, const Range& xr, const Range& yr) {
  std::array<std::size_t, 4> hits{};
  auto count = [&](double x, double y) {
    const double u = (x - xr.first) / (xr.second - xr.first);
    const double v = (y - yr.first) / (yr.second - yr.first);
    const bool left = u >= 0.0 && u <= 0.45, right = u >= 0.55 && u <= 1.0;
    const bool low = v >= 0.0 && v <= 0.4, high = v >= 0.6 && v <= 1.0;
    hits[0] += left && low;
    hits[1] += right && low;
    hits[2] += left && high;
    hits[3] += right && high;
  };
  for (const Series& s : p.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) count(s.x[i], s.y[i]);
  for (const Marker& m : p.markers) count(m.x, m.y);
  int best = 3;
  for (int c : {2, 1, 0})
    if (hits[c] < hits[best]) best = c;
  return best;
}

bool has_labels(const Panel& p) {
  return std::any_of(p.series.begin(), p.series.end(), [](auto& s) { return !s.label.empty(); }) ||
         std::any_of(p.markers.begin(), p.markers.end(), [](auto& m) { return !m.label.empty(); });
}

// MathGL puts a legend at "corner" (0 or 1) of an inner box that is only
// 0.607 times the size of the inplot (measured with MathGL 8.0.1), so the
// legend is drawn in an inplot enlarged by 1/0.607 around the frame, which
// puts the legend's corner kLegendInset text units inside the frame's.
// Its text also comes out at about 0.6 of the font size, hence the scale.
// Entries are added only here because every InPlot() clears them.
void draw_legend(mglGraph& gr, const Figure& fig, const Panel& p, const Box& frame, int corner) {
  constexpr double kInner = 0.607, kTextScale = 1.7;
  const double inset = kLegendInset * text_unit(fig);
  const double cx = 0.5 * (frame.left + frame.right), cy = 0.5 * (frame.top + frame.bottom);
  const double hx = (0.5 * (frame.right - frame.left) - inset) / kInner;
  const double hy = (0.5 * (frame.bottom - frame.top) - inset) / kInner;
  const Box box{cx - hx, cy - hy, cx + hx, cy + hy};
  enter_box(gr, fig, box, {0.0, 1.0}, {0.0, 1.0}, kTextScale);
  gr.ClearLegend();
  for (std::size_t i = 0; i < p.series.size(); ++i)
    if (!p.series[i].label.empty())
      gr.AddLegend(literal(p.series[i].label).c_str(),
                   p.series[i].points ? (std::string(p.series[i].style.empty() ? kCycle[i % kCycle.size()]
                                                                              : p.series[i].style.c_str()) +
                                         " #s").c_str()
                                      : pen(fig, p.series[i], i, shorter_side(box)).c_str());
  for (const Marker& m : p.markers)
    if (!m.label.empty()) gr.AddLegend(literal(m.label).c_str(), kMarkerSample);
  gr.Legend((corner & 1) ? 1.0 : 0.0, (corner & 2) ? 1.0 : 0.0, "#", "value 0.05");
}

// MathGL wants the labels as one '\n'-separated wide string; '-' becomes a
// real minus sign, as in typeset figures.
void set_ticks(mglGraph& gr, char axis, const Ticks& t) {
  std::wstring all;
  for (const std::string& label : t.labels) {
    if (!all.empty()) all += L'\n';
    for (char c : label) all += c == '-' ? L'\u2212' : wchar_t(c);
  }
  gr.SetTicksVal(axis, mglData(t.values), all.c_str());
}

void draw_axes(mglGraph& gr, const Layout& l) {
  set_ticks(gr, 'x', l.x_ticks);
  set_ticks(gr, 'y', l.y_ticks);
  gr.SetRotatedText(false);  // horizontal y tick labels read better
  gr.SetTickSkip(false);     // the tick steps already leave room for every label
  gr.Axis("xy");
  gr.Box("k", true);
}

// Titles and axis labels are placed by hand: MathGL's Label() positions
// assume its own margins and collide with horizontal tick labels.
void draw_texts(mglGraph& gr, const Figure& fig, const Panel& p, const Layout& l) {
  const double u = text_unit(fig);
  const Box& f = l.frame;
  const double cx = 0.5 * (f.left + f.right), cy = 0.5 * (f.top + f.bottom);
  if (!p.title.empty()) put_text(gr, fig, cx, f.top - kTitleAt * u, p.title, 1.25);
  if (!p.x_label.empty()) put_text(gr, fig, cx, f.bottom + kXLabelAt * u, p.x_label, 1.15);
  if (!p.y_label.empty())
    put_text(gr, fig, f.left - (l.y_room + kYLabelGap) * u, cy, p.y_label, 1.15, true);
}

void draw_panel(mglGraph& gr, const Figure& fig, const Panel& p, const Layout& l) {
  enter_box(gr, fig, l.frame, l.x, l.y);
  draw_spans(gr, p, l.x, l.y);
  draw_cells(gr, p, l.x, l.y);
  draw_axes(gr, l);
  const PenBox pens = pen_box(l.frame, l.x, l.y);
  enter_box(gr, fig, pens.box, pens.x, pens.y);
  draw_series(gr, fig, p, l);
  draw_markers(gr, fig, p, l);
  if (p.legend && has_labels(p)) draw_legend(gr, fig, p, l.frame, legend_corner(p, l.x, l.y));
  draw_texts(gr, fig, p, l);
}

void render(mglGraph& gr, const Figure& fig) {
  gr.SetMarkSize(1.0);
  gr.Clf(1.0, 1.0, 1.0);
  const std::vector<Layout> layout = plan(fig);
  for (std::size_t i = 0; i < fig.panels.size(); ++i) draw_panel(gr, fig, fig.panels[i], layout[i]);
  if (!fig.title.empty())
    put_text(gr, fig, 0.5 * fig.width, 0.5 * title_band(fig), fig.title, 1.5);
}

// ---------------------------------------------------------------- output ---

// A complete PNG starts with the signature and ends with the IEND chunk;
// checking both catches a file cut short (e.g. by a full disk).
bool is_complete_png(const std::string& file) {
  static constexpr unsigned char kHead[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  static constexpr unsigned char kTail[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  std::ifstream in(file, std::ios::binary);
  char head[8] = {}, tail[12] = {};
  if (!in.read(head, sizeof head)) return false;
  if (!in.seekg(-12, std::ios::end) || !in.read(tail, sizeof tail)) return false;
  return std::memcmp(head, kHead, sizeof head) == 0 && std::memcmp(tail, kTail, sizeof tail) == 0;
}

// Creates an empty, uniquely named file next to path (same directory, so the
// final rename is atomic). Creating it ourselves, rather than letting MathGL
// fopen it, turns "cannot write here" into a precise errno message. Unlike
// mkstemp this keeps the usual 0666 & ~umask permissions for the result.
std::string make_temp_beside(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + "-" +
                            std::to_string(counter.fetch_add(1));
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return tmp;
    }
    if (errno != EEXIST) break;  // a leftover from an earlier process: try the next name
  }
  fail(path, std::string("cannot create a file in its directory: ") + std::strerror(errno));
}

// MathGL reports write errors only as a warning string, so the result is
// verified by reading the file back; only a complete PNG replaces path.
void write_atomically(mglGraph& gr, const std::string& path) {
  const std::string tmp = make_temp_beside(path);
  gr.WritePNG(tmp.c_str(), "", false);
  if (!is_complete_png(tmp)) {
    std::remove(tmp.c_str());
    const char* msg = gr.Message();
    fail(path, std::string("MathGL did not write a PNG") + (msg && *msg ? ": " + std::string(msg) : ""));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    fail(path, std::string("cannot replace the file: ") + std::strerror(err));
  }
}

}  // namespace

void write_png(const Figure& fig, const std::string& path) {
  check_figure(fig, path);
  // MathGL keeps process-wide state (default font, message buffer) and does
  // not document mglGraph as safe to use from several threads at once.
  static std::mutex mathgl;
  const std::lock_guard<std::mutex> lock(mathgl);
  mglGraph gr(0, fig.width, fig.height);
  render(gr, fig);
  write_atomically(gr, path);
}

}  // namespace has::plot
