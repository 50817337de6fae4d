#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace has {
namespace {

constexpr float kMuscleRgb[3] = {0.98f, 0.50f, 0.15f};
constexpr float kMotorRgb[3] = {0.20f, 0.88f, 0.38f};
constexpr int kCompactWidth = 480;

// The smallest of 1, 2, 5 times a power of ten at or above v (v > 0).
double nice_ceil(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v * (1.0 - 1e-9)) return m * p;
  return 10.0 * p;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

OverlayPainter::OverlayPainter(OverlayStyle style)
    : style_(style), figure_(std::make_unique<mjvFigure>()) {
  mjvFigure& f = *figure_;
  mjv_defaultFigure(&f);
  f.flg_legend = 0;  // the panel's header names the lines
  f.flg_ticklabel[0] = 1;
  f.flg_ticklabel[1] = 1;
  f.flg_extend = 0;
  f.flg_symmetric = 1;
  f.linewidth = 2.0f;
  f.gridsize[0] = 4;
  f.gridsize[1] = 3;
  const float figure_rgba[4] = {0.0f, 0.0f, 0.0f, 0.0f};  // the panel draws the background
  const float pane_rgba[4] = {0.10f, 0.10f, 0.12f, 0.60f};
  const float legend_rgba[4] = {0.0f, 0.0f, 0.0f, 0.50f};
  const float grid_rgb[3] = {0.45f, 0.45f, 0.50f};
  const float text_rgb[3] = {1.0f, 1.0f, 1.0f};
  std::copy(figure_rgba, figure_rgba + 4, f.figurergba);
  std::copy(pane_rgba, pane_rgba + 4, f.panergba);
  std::copy(legend_rgba, legend_rgba + 4, f.legendrgba);
  std::copy(grid_rgb, grid_rgb + 3, f.gridrgb);
  std::copy(text_rgb, text_rgb + 3, f.textrgb);
  std::copy(kMuscleRgb, kMuscleRgb + 3, f.linergb[0]);
  std::copy(kMotorRgb, kMotorRgb + 3, f.linergb[1]);
  std::snprintf(f.linename[0], sizeof f.linename[0], "muscles");
  std::snprintf(f.linename[1], sizeof f.linename[1], "motor");
  f.title[0] = 0;
  std::snprintf(f.xformat, sizeof f.xformat, "%%.1f");
  std::snprintf(f.yformat, sizeof f.yformat, "%%.0f");
  std::snprintf(f.minwidth, sizeof f.minwidth, "-00");
}

OverlayPainter::~OverlayPainter() = default;

void OverlayPainter::draw(const OverlayInfo& info, const OverlayScene& scene,
                          const mjrRect& viewport, const mjrContext& con, OverlayText* text) {
  if (viewport.width <= 0 || viewport.height <= 0) return;
  MujocoOverlayText mujoco_text(con);
  OverlayText& t = text ? *text : mujoco_text;
  // Below kCompactWidth only the essentials fit beside the ankle: the caption band
  // and the torque bars.
  const bool compact = viewport.width < kCompactWidth;
  draw_text_block(info, compact ? std::numeric_limits<double>::quiet_NaN() : scene.theta,
                  viewport, t, compact);
  if (style_.key && !compact) draw_key(scene, viewport, t);
  draw_torque_bars(info, viewport, t, compact);
  if (!compact) draw_history(info, viewport, con, t);
}

void OverlayPainter::draw_text_block(const OverlayInfo& info, double theta,
                                     const mjrRect& viewport, OverlayText& text, bool compact) {
  // A caption band across the top: the title on the left, the time on the right.
  const int ch = text.line_height(), pad = std::max(3, ch / 4);
  const int band_h = ch + 2 * pad;
  const int band_bottom = viewport.bottom + viewport.height - band_h;
  mjr_rectangle({viewport.left, band_bottom, viewport.width, band_h}, 0.0f, 0.0f, 0.0f, 0.6f);
  const float white[3] = {1, 1, 1};
  const std::string time = format("t = %.2f s", info.time);
  const int time_w = text.width(time);
  text.text(viewport.left + viewport.width - 2 * pad - time_w, band_bottom + pad, time, white);
  if (!info.title.empty()) {
    // Cut a title that would run into the time.
    std::string title = info.title;
    const int room = viewport.width - time_w - 6 * pad;
    while (!title.empty() && text.width(title) > room) title.pop_back();
    text.text(viewport.left + 2 * pad, band_bottom + pad, title, white);
  }

  if (compact) return;

  // Below it on the left: cost, target, current angle.
  mjrRect rest = viewport;
  rest.height = std::max(0, viewport.height - band_h - 2);
  std::string labels, values;
  auto line = [&](const char* label, const std::string& value) {
    if (!labels.empty()) {
      labels += '\n';
      values += '\n';
    }
    labels += label;
    values += value;
  };
  if (std::isfinite(info.cost))
    line("cost", format("%.3g", info.cost));  // costs span 1e-5 (motor) to 10
  line("target", format("%+.2f rad", info.target_theta));
  if (std::isfinite(theta)) line("angle", format("%+.2f rad", theta));
  text.block(mjGRID_TOPLEFT, rest, labels, values);
}

void OverlayPainter::draw_key(const OverlayScene& scene, const mjrRect& viewport,
                              OverlayText& text) {
  // Top right, below the caption band: what the colours and shapes in the scene mean.
  std::string lines = "orange: pressure\ndashed: slack\narc: motor torque";
  if (scene.ghosts) lines += "\npale links: plan";
  int widest = 0;
  for (std::size_t start = 0;;) {
    const std::size_t end = lines.find('\n', start);
    widest = std::max(widest, text.width(lines.substr(start, end - start)));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  // Only where it fits beside the ankle (the crossbar ends at about 63 % of the width).
  if (widest + 3 * kOverlayPad > 0.35 * viewport.width) return;
  const int ch = text.line_height(), pad = std::max(3, ch / 4);
  mjrRect rest = viewport;
  rest.height = std::max(0, viewport.height - (ch + 2 * pad) - 2);
  text.block(mjGRID_TOPRIGHT, rest, lines, "");
}

void OverlayPainter::draw_torque_bars(const OverlayInfo& info, const mjrRect& viewport,
                                      OverlayText& text, bool compact) {
  const int ch = text.line_height();
  const int pad = std::max(4, ch / 3);
  const double scale = style_.torque_full_scale > 0.0 ? style_.torque_full_scale : 16.0;
  const std::string names[2] = {"muscles", "motor"};
  const double taus[2] = {info.tau_a, info.tau_m};
  const float* colours[2] = {kMuscleRgb, kMotorRgb};

  const int label_w = std::max(text.width(names[0]), text.width(names[1])) + pad;
  const int value_w = text.width("-00.0") + pad;
  const int min_track = 60;
  const int panel_w = std::min(
      viewport.width - 2 * kOverlayPad,
      std::max(static_cast<int>((compact ? 0.62 : 0.46) * viewport.width),
               label_w + value_w + 3 * pad + min_track));
  const int row_h = ch + pad;
  const int panel_h = pad + ch + pad + 2 * row_h + pad;
  const int left = viewport.left + kOverlayPad, bottom = viewport.bottom + kOverlayPad;
  mjr_rectangle({left, bottom, panel_w, panel_h}, 0, 0, 0, 0.55f);

  const float white[3] = {1, 1, 1}, grey[3] = {0.75f, 0.75f, 0.75f};
  text.text(left + pad, bottom + panel_h - pad - ch, "torque [N m]", white);
  if (!compact) {
    const std::string scale_txt = format("scale +-%g", scale);
    text.text(left + panel_w - pad - text.width(scale_txt), bottom + panel_h - pad - ch, scale_txt, grey);
  }

  const int track_left = left + pad + label_w;
  const int track_w = std::max(10, panel_w - 3 * pad - label_w - value_w);
  const int half = track_w / 2;
  const int centre = track_left + half;
  for (int k = 0; k < 2; ++k) {
    const int row_bottom = bottom + pad + (1 - k) * row_h;
    text.text(left + pad, row_bottom + pad / 2, names[k], colours[k]);
    // Track, ticks every 5 N m, the bar, then the zero line on top.
    mjr_rectangle({track_left, row_bottom, 2 * half, ch}, 1, 1, 1, 0.15f);
    for (double t = 5.0; t < scale; t += 5.0) {
      const int dx = static_cast<int>(std::lround(t / scale * half));
      mjr_rectangle({centre + dx, row_bottom, 1, ch / 3}, 1, 1, 1, 0.5f);
      mjr_rectangle({centre - dx, row_bottom, 1, ch / 3}, 1, 1, 1, 0.5f);
    }
    const double tau = std::isfinite(taus[k]) ? taus[k] : 0.0;
    const double f = std::clamp(tau / scale, -1.0, 1.0);
    const int len = static_cast<int>(std::lround(std::abs(f) * half));
    if (len > 0) {
      const int x = f >= 0.0 ? centre : centre - len;
      mjr_rectangle({x, row_bottom + 2, len, ch - 4}, colours[k][0], colours[k][1],
                    colours[k][2], 1.0f);
    }
    mjr_rectangle({centre - 1, row_bottom - 1, 2, ch + 2}, 1, 1, 1, 1);
    text.text(track_left + 2 * half + pad, row_bottom + pad / 2, format("%+.1f", tau), white);
  }
}

void OverlayPainter::draw_history(const OverlayInfo& info, const mjrRect& viewport,
                                  const mjrContext& con, OverlayText& text) {
  mjvFigure& f = *figure_;
  const std::size_t n = std::min({info.history_t.size(), info.history_tau_a.size(),
                                  info.history_tau_m.size()});
  const double t1 = info.time, t0 = t1 - style_.history_window;
  // The points inside the window, thinned to the figure's capacity.
  std::size_t first = 0;
  while (first < n && info.history_t[first] < t0) ++first;
  std::size_t last = first;
  while (last < n && info.history_t[last] <= t1 + 1e-9) ++last;
  const std::size_t count = last - first;
  // A window that scrolls once full; before that the data fill it from the left.
  double x0 = t0, x1 = t1;
  if (count > 0 && info.history_t[first] > t0 + 1e-9) {
    x0 = info.history_t[first];
    x1 = std::max(t1, x0 + style_.history_window);
  }
  const std::size_t stride = count > mjMAXLINEPNT ? (count + mjMAXLINEPNT - 1) / mjMAXLINEPNT : 1;
  const std::vector<double>* ys[2] = {&info.history_tau_a, &info.history_tau_m};
  for (int line = 0; line < 2; ++line) {
    int p = 0;
    for (std::size_t i = first; i < last && p < mjMAXLINEPNT; i += stride, ++p) {
      f.linedata[line][2 * p] = static_cast<float>(info.history_t[i]);
      f.linedata[line][2 * p + 1] = static_cast<float>((*ys[line])[i]);
    }
    f.linepnt[line] = p;
  }
  f.range[0][0] = static_cast<float>(x0);
  f.range[0][1] = static_cast<float>(x1);
  // Symmetric about zero, at least +-1 N m, to a round number.
  double peak = 0.0;
  for (int line = 0; line < 2; ++line)
    for (int i = 0; i < f.linepnt[line]; ++i)
      if (std::isfinite(f.linedata[line][2 * i + 1]))
        peak = std::max(peak, static_cast<double>(std::abs(f.linedata[line][2 * i + 1])));
  const float ymax = static_cast<float>(nice_ceil(std::max(1.0, peak)));
  f.range[1][0] = -ymax;
  f.range[1][1] = ymax;

  // A panel with a header naming the lines in their colours, the figure below it.
  const int ch = text.line_height(), pad = std::max(4, ch / 3);
  const int w = std::max(120, static_cast<int>(0.40 * viewport.width));
  const int h = std::max(90, static_cast<int>(0.36 * viewport.height));
  const int left = viewport.left + viewport.width - w - kOverlayPad;
  const int bottom = viewport.bottom + kOverlayPad;
  mjr_rectangle({left, bottom, w, h}, 0, 0, 0, 0.55f);
  const int header_y = bottom + h - pad - ch;
  int x = left + pad;
  const float white[3] = {1, 1, 1};
  text.text(x, header_y, "muscles", kMuscleRgb);
  x += text.width("muscles") + text.width("  ");
  text.text(x, header_y, "motor", kMotorRgb);
  const std::string unit = "[N m]";
  text.text(left + w - pad - text.width(unit), header_y, unit, white);
  const mjrRect rect{left, bottom, w, h - ch - pad};
  mjr_figure(rect, &f, &con);
}

}  // namespace has
