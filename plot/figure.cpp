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
#include <stdexcept>
#include <string_view>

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
  return {lo, hi};
}

Range axis_range(const Panel& p, bool want_x) {
  const auto& fixed = want_x ? p.x_range : p.y_range;
  if (fixed) return *fixed;
  const Range e = data_extent(p, want_x);
  return padded(e.first, e.second);
}

// ---------------------------------------------------------------- layout ---

// Everything is sized in "text units" u (the height of a capital letter, in
// pixels) so margins grow with the text; u grows with the image so a large
// image looks like an enlarged small one.
constexpr double kUnitsPerMinSide = 1.0 / 64.0;

// Pixel rectangle, origin at the top-left corner of the image.
struct Box {
  double left, top, right, bottom;
};

double shorter_side(const Box& b) { return std::min(b.right - b.left, b.bottom - b.top); }

double text_unit(const Figure& fig) {
  return std::min(fig.width, fig.height) * kUnitsPerMinSide;
}

double title_band(const Figure& fig) {
  return text_unit(fig) * (fig.title.empty() ? 0.5 : 3.6);
}

Box cell_box(const Figure& fig, std::size_t index) {
  const double band = title_band(fig);
  const double w = double(fig.width) / fig.cols;
  const double h = (fig.height - band) / fig.rows;
  const double r = double(index / static_cast<std::size_t>(fig.cols));
  const double c = double(index % static_cast<std::size_t>(fig.cols));
  return {c * w, band + r * h, (c + 1) * w, band + (r + 1) * h};
}

// Margins around the axes frame, in text units. Fixed rather than measured
// from the tick labels so that stacked panels line up; y tick labels up to
// about six characters ("-0.025") fit.
constexpr double kTickRoom = 4.4;    // y tick labels, left of the frame
constexpr double kYLabelAt = 5.3;    // centre of the rotated y label
constexpr double kXTickRoom = 2.2;   // x tick labels, under the frame
constexpr double kXLabelAt = 3.2;    // centre of the x label
constexpr double kTitleAt = 1.3;     // centre of the panel title
constexpr double kLegendInset = 0.6; // legend box to frame

// The axes frame inside a cell, leaving room for tick labels, axis labels
// and the title; never thinner than a quarter of the cell, so a crowded grid
// degrades into overlapping text rather than an inverted box.
Box frame_box(const Figure& fig, const Panel& p, const Box& cell) {
  const double u = text_unit(fig);
  const double left = u * (p.y_label.empty() ? kTickRoom + 0.6 : kYLabelAt + 1.4);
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
// shorter side: about 1 + (digit - 1) * side / 450 px (measured, 8.0.1).
// Choosing the digit per inplot keeps strokes about kStroke text units
// wide in every panel.
constexpr double kStroke = 0.18;

char width_digit(const Figure& fig, double side) {
  const double px = kStroke * text_unit(fig);
  const double digit = 1.0 + std::ceil((px - 1.0) * 450.0 / side);
  return static_cast<char>('0' + std::clamp(static_cast<int>(digit), 2, 9));
}

// The series' own style if given, else the next colour of the cycle.
std::string pen(const Series& s, std::size_t i, char width) {
  if (!s.style.empty()) return s.style;
  return std::string(kCycle[i % kCycle.size()]) + "-" + width;
}

constexpr const char* kShade = "{xD9D9D9}";

// Legend sample of a marker: no line (" "), a large 'x'. In the plot itself
// markers are drawn as two strokes because MathGL marks are always 1 px thin.
constexpr const char* kMarkerSample = "k 4x";
constexpr double kMarkerHalf = 0.8;  // half the size of a marker, text units

void draw_spans(mglGraph& gr, const Panel& p, const Range& xr, const Range& yr) {
  for (const Span& s : p.shaded) {
    const double a = std::max(s.x_begin, xr.first), b = std::min(s.x_end, xr.second);
    if (!(a < b)) continue;  // outside the visible range or zero width
    const double z = kZBack;
    gr.Face(mglPoint(a, yr.first, z), mglPoint(b, yr.first, z), mglPoint(a, yr.second, z),
            mglPoint(b, yr.second, z), kShade);
  }
}

void draw_series(mglGraph& gr, const Panel& p, char width) {
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    const mglData x(s.x), y(s.y), z(std::vector<double>(s.x.size(), kZLines));
    gr.Plot(x, y, z, pen(s, i, width).c_str());
  }
}

void draw_markers(mglGraph& gr, const Figure& fig, const Panel& p, const Box& frame,
                  const Range& xr, const Range& yr, char width) {
  const double half = kMarkerHalf * text_unit(fig);
  const double dx = half * (xr.second - xr.first) / (frame.right - frame.left);
  const double dy = half * (yr.second - yr.first) / (frame.bottom - frame.top);
  const std::string style = std::string("k-") + width;
  for (const Marker& m : p.markers) {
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
  const char width = width_digit(fig, shorter_side(box));
  gr.ClearLegend();
  for (std::size_t i = 0; i < p.series.size(); ++i)
    if (!p.series[i].label.empty())
      gr.AddLegend(literal(p.series[i].label).c_str(), pen(p.series[i], i, width).c_str());
  for (const Marker& m : p.markers)
    if (!m.label.empty()) gr.AddLegend(literal(m.label).c_str(), kMarkerSample);
  gr.Legend((corner & 1) ? 1.0 : 0.0, (corner & 2) ? 1.0 : 0.0, "#", "value 0.05");
}

// A 1-2-5 tick step giving at most max_ticks intervals over span. MathGL's
// own choice depends only on the range, which crowds flat stacked panels.
double nice_step(double span, double max_ticks) {
  const double raw = span / std::max(1.0, max_ticks);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw * (1.0 - 1e-9)) return m * decade;
  return 10.0 * decade;
}

// Ticks at least kXTickGap / kYTickGap text units apart.
constexpr double kXTickGap = 6.0, kYTickGap = 2.0;

void draw_axes(mglGraph& gr, const Figure& fig, const Box& frame, const Range& xr,
               const Range& yr) {
  const double u = text_unit(fig);
  const double xs = nice_step(xr.second - xr.first, (frame.right - frame.left) / (kXTickGap * u));
  const double ys = nice_step(yr.second - yr.first, (frame.bottom - frame.top) / (kYTickGap * u));
  gr.SetTicks('x', xs, 4, 0.0);  // 4 minor ticks: 1-2-5 steps split evenly in 5
  gr.SetTicks('y', ys, 4, 0.0);
  gr.SetRotatedText(false);  // horizontal y tick labels read better
  gr.Axis("xy");
  gr.Box("k", true);
}

// Titles and axis labels are placed by hand: MathGL's Label() positions
// assume its own margins and collide with horizontal tick labels.
void draw_texts(mglGraph& gr, const Figure& fig, const Panel& p, const Box& frame) {
  const double u = text_unit(fig);
  const double cx = 0.5 * (frame.left + frame.right), cy = 0.5 * (frame.top + frame.bottom);
  if (!p.title.empty()) put_text(gr, fig, cx, frame.top - kTitleAt * u, p.title, 1.25);
  if (!p.x_label.empty()) put_text(gr, fig, cx, frame.bottom + kXLabelAt * u, p.x_label, 1.15);
  if (!p.y_label.empty())
    put_text(gr, fig, frame.left - kYLabelAt * u, cy, p.y_label, 1.15, true);
}

void draw_panel(mglGraph& gr, const Figure& fig, std::size_t index) {
  const Panel& p = fig.panels[index];
  const Box frame = frame_box(fig, p, cell_box(fig, index));
  const Range xr = axis_range(p, true), yr = axis_range(p, false);
  enter_box(gr, fig, frame, xr, yr);
  draw_spans(gr, p, xr, yr);
  const char width = width_digit(fig, shorter_side(frame));
  draw_series(gr, p, width);
  draw_markers(gr, fig, p, frame, xr, yr, width);
  draw_axes(gr, fig, frame, xr, yr);
  if (p.legend && has_labels(p)) draw_legend(gr, fig, p, frame, legend_corner(p, xr, yr));
  draw_texts(gr, fig, p, frame);
}

void render(mglGraph& gr, const Figure& fig) {
  gr.SetMarkSize(1.0);
  gr.Clf(1.0, 1.0, 1.0);
  for (std::size_t i = 0; i < fig.panels.size(); ++i) draw_panel(gr, fig, i);
  if (!fig.title.empty())
    put_text(gr, fig, 0.5 * fig.width, 0.5 * title_band(fig), fig.title, 1.5);
}

// ---------------------------------------------------------------- output ---

bool looks_like_png(const std::string& file) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::ifstream in(file, std::ios::binary);
  char head[8] = {};
  if (!in.read(head, sizeof head)) return false;
  return std::memcmp(head, kSignature, sizeof head) == 0;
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
  if (!looks_like_png(tmp)) {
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
  mglGraph gr(0, fig.width, fig.height);
  render(gr, fig);
  write_atomically(gr, path);
}

}  // namespace has::plot
