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

double text_unit(const Figure& fig) {
  return std::min(fig.width, fig.height) * kUnitsPerMinSide;
}

double title_band(const Figure& fig) {
  return text_unit(fig) * (fig.title.empty() ? 0.5 : 3.2);
}

Box cell_box(const Figure& fig, std::size_t index) {
  const double band = title_band(fig);
  const double w = double(fig.width) / fig.cols;
  const double h = (fig.height - band) / fig.rows;
  const double r = double(index / static_cast<std::size_t>(fig.cols));
  const double c = double(index % static_cast<std::size_t>(fig.cols));
  return {c * w, band + r * h, (c + 1) * w, band + (r + 1) * h};
}

// The axes frame inside a cell, leaving room for tick labels, axis labels
// and the title; never thinner than a quarter of the cell, so a crowded grid
// degrades into overlapping text rather than an inverted box.
Box frame_box(const Figure& fig, const Panel& p, const Box& cell) {
  const double u = text_unit(fig);
  const double left = u * (p.y_label.empty() ? 5.0 : 7.0);
  const double bottom = u * (p.x_label.empty() ? 2.6 : 4.6);
  const double top = u * (p.title.empty() ? 1.2 : 3.0);
  const double right = u * 2.0;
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
// of cap height u pixels.
void enter_box(mglGraph& gr, const Figure& fig, const Box& b, const Range& xr, const Range& yr) {
  const double w = fig.width, h = fig.height;
  gr.InPlot(b.left / w, b.right / w, 1.0 - b.bottom / h, 1.0 - b.top / h, false);
  // MathGL shrinks every inplot by a "plot factor" (1.55) to leave room for
  // rotation; it must be reset after InPlot, which restores the default.
  gr.SetPlotFactor(1.0);
  // MathGL scales text with min(inplot width, inplot height) in pixels:
  // font size 1 has a cap height of that / 78.3. Undo that so text has the
  // same size in every panel, however flat.
  const double side = std::min(b.right - b.left, b.bottom - b.top);
  gr.SetFontSize(78.3 * text_unit(fig) / side);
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

// Centred text with its vertical centre at pixel (x, y) of the image.
void put_text(mglGraph& gr, const Figure& fig, double x, double y, const std::string& text,
              double scale) {
  enter_box(gr, fig, {0.0, 0.0, double(fig.width), double(fig.height)}, {0.0, 1.0}, {0.0, 1.0});
  const double fx = x / fig.width, fy = 1.0 - y / fig.height;
  gr.Puts(mglPoint(fx, fy), literal(text).c_str(), "k:CV", -scale);
}

// --------------------------------------------------------------- drawing ---

// A colour-blind-friendly cycle (Okabe-Ito, minus yellow which is invisible
// on white), solid lines, width 2.
constexpr std::array<const char*, 7> kCycle = {
    "{x0072B2}-2", "{xD55E00}-2", "{x009E73}-2", "{xCC79A7}-2",
    "{x56B4E9}-2", "{xE69F00}-2", "k-2"};

std::string pen(const Series& s, std::size_t i) {
  return s.style.empty() ? kCycle[i % kCycle.size()] : s.style;
}

constexpr const char* kShade = "{xD9D9D9}";
constexpr const char* kMarker = "k3x";

void draw_spans(mglGraph& gr, const Panel& p, const Range& xr, const Range& yr) {
  for (const Span& s : p.shaded) {
    const double a = std::max(s.x_begin, xr.first), b = std::min(s.x_end, xr.second);
    if (!(a < b)) continue;  // outside the visible range or zero width
    const double z = kZBack;
    gr.Face(mglPoint(a, yr.first, z), mglPoint(b, yr.first, z), mglPoint(a, yr.second, z),
            mglPoint(b, yr.second, z), kShade);
  }
}

void draw_series(mglGraph& gr, const Panel& p) {
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    const mglData x(s.x), y(s.y), z(std::vector<double>(s.x.size(), kZLines));
    const std::string style = pen(s, i);
    gr.Plot(x, y, z, style.c_str());
    if (!s.label.empty()) gr.AddLegend(literal(s.label).c_str(), style.c_str());
  }
}

void draw_markers(mglGraph& gr, const Panel& p) {
  for (const Marker& m : p.markers) {
    gr.Mark(mglPoint(m.x, m.y, kZFront), kMarker);
    // " " = no line in the legend sample, only the mark.
    if (!m.label.empty()) gr.AddLegend(literal(m.label).c_str(), "k 3x");
  }
}

// MathGL legend corners: 0 bottom-left, 1 bottom-right, 2 top-left,
// 3 top-right. The legend goes where it hides the fewest data points;
// ties prefer the top-right, the conventional place.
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

void draw_axes(mglGraph& gr, const Panel& p) {
  gr.Axis("xy");
  gr.Box("k", true);
  if (!p.x_label.empty()) gr.Label('x', literal(p.x_label).c_str(), 0);
  if (!p.y_label.empty()) gr.Label('y', literal(p.y_label).c_str(), 0);
}

void draw_panel(mglGraph& gr, const Figure& fig, std::size_t index) {
  const Panel& p = fig.panels[index];
  const Box cell = cell_box(fig, index);
  const Box frame = frame_box(fig, p, cell);
  const Range xr = axis_range(p, true), yr = axis_range(p, false);
  enter_box(gr, fig, frame, xr, yr);
  gr.ClearLegend();
  draw_spans(gr, p, xr, yr);
  draw_series(gr, p);
  draw_markers(gr, p);
  draw_axes(gr, p);
  if (p.legend && has_labels(p)) gr.Legend(legend_corner(p, xr, yr), "#", "value 0.05");
  if (!p.title.empty())
    put_text(gr, fig, 0.5 * (frame.left + frame.right), frame.top - 1.4 * text_unit(fig),
             p.title, 1.2);
}

void render(mglGraph& gr, const Figure& fig) {
  gr.SetMarkSize(1.0);
  gr.Clf(1.0, 1.0, 1.0);
  for (std::size_t i = 0; i < fig.panels.size(); ++i) draw_panel(gr, fig, i);
  if (!fig.title.empty()) put_text(gr, fig, 0.5 * fig.width, 0.5 * title_band(fig), fig.title, 1.5);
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
