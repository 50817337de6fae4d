#include "app/studio/plot_widget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace has::studio {
namespace {

struct Range {
  double lo = 0.0, hi = 1.0;
};

// The data's extent with a margin, never empty (a flat line gets a unit band).
Range fit(const std::vector<PlotSeries>& series, bool x_axis, const std::vector<PlotMarker>& markers) {
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : series)
    for (double v : x_axis ? s.x : s.y)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  for (const PlotMarker& m : markers) {
    const double v = x_axis ? m.x : m.y;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) return {};
  if (hi - lo < 1e-9) return {lo - 0.5, hi + 0.5};
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

Range widened(Range r, const PlotAxes& axes) {
  if (axes.y_include) {
    r.lo = std::min(r.lo, axes.y_include->first);
    r.hi = std::max(r.hi, axes.y_include->second);
  }
  if (r.hi - r.lo < axes.y_min_span) {
    const double mid = 0.5 * (r.lo + r.hi);
    r = {mid - 0.5 * axes.y_min_span, mid + 0.5 * axes.y_min_span};
  }
  return r;
}

// A "nice" tick spacing (1, 2 or 5 times a power of ten) giving about `count` ticks.
double tick_step(const Range& r, int count) {
  const double raw = (r.hi - r.lo) / std::max(1, count);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw) return m * power;
  return 10.0 * power;
}

// Along the polyline, 6 px drawn, 4 px left out.
void draw_dashed(ImDrawList* dl, const std::vector<ImVec2>& points, ImU32 colour, float thickness) {
  constexpr float kOn = 6.0f, kPeriod = 10.0f;
  float phase = 0.0f;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const ImVec2 a = points[i - 1], b = points[i];
    const float length = std::hypot(b.x - a.x, b.y - a.y);
    for (float at = 0.0f; at < length;) {
      const float in_period = std::fmod(phase + at, kPeriod);
      const float step = std::min(length - at, in_period < kOn ? kOn - in_period : kPeriod - in_period);
      if (in_period < kOn) {
        const float t0 = at / length, t1 = (at + step) / length;
        dl->AddLine(ImVec2(a.x + (b.x - a.x) * t0, a.y + (b.y - a.y) * t0),
                    ImVec2(a.x + (b.x - a.x) * t1, a.y + (b.y - a.y) * t1), colour, thickness);
      }
      at += std::max(step, 1e-3f);
    }
    phase = std::fmod(phase + length, kPeriod);
  }
}

std::optional<std::pair<double, double>> log_range(const std::optional<std::pair<double, double>>& r) {
  if (!r || !(r->first > 0.0) || !(r->second > r->first)) return std::nullopt;
  return std::make_pair(std::log10(r->first), std::log10(r->second));
}

void draw_tick_label(ImDrawList* dl, ImVec2 at, ImU32 colour, double v, bool log_axis) {
  char label[32];
  if (log_axis) std::snprintf(label, sizeof label, "%g", std::pow(10.0, std::round(v)));
  else std::snprintf(label, sizeof label, "%.3g", std::abs(v) < 1e-12 ? 0.0 : v);
  dl->AddText(at, colour, label);
}

}  // namespace

PlotAxes linear_axes(const PlotAxes& axes) {
  PlotAxes out = axes;
  if (axes.x_log) {
    out.x_range = log_range(axes.x_range);
    if (axes.cursor_x)
      out.cursor_x = *axes.cursor_x > 0.0 ? std::optional(std::log10(*axes.cursor_x)) : std::nullopt;
  }
  if (axes.y_log) {
    out.y_range = log_range(axes.y_range);
    out.y_include = log_range(axes.y_include);
    out.y_min_span = 0.0;
  }
  return out;
}

std::vector<PlotSeries> linear_series(const PlotAxes& axes, const std::vector<PlotSeries>& series) {
  if (!axes.x_log && !axes.y_log) return series;
  std::vector<PlotSeries> out;
  for (const PlotSeries& s : series) {
    PlotSeries l = s;
    l.x.clear();
    l.y.clear();
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if ((axes.x_log && !(s.x[i] > 0.0)) || (axes.y_log && !(s.y[i] > 0.0))) continue;
      l.x.push_back(axes.x_log ? std::log10(s.x[i]) : s.x[i]);
      l.y.push_back(axes.y_log ? std::log10(s.y[i]) : s.y[i]);
    }
    out.push_back(std::move(l));
  }
  return out;
}

std::pair<double, double> fitted_y_range(const PlotAxes& axes, const std::vector<PlotSeries>& series,
                                         const std::vector<PlotMarker>& markers) {
  if (axes.y_range) return *axes.y_range;
  const Range r = widened(fit(series, false, markers), axes);
  return {r.lo, r.hi};
}

void plot(const char* id, ImVec2 size, const PlotAxes& axes_in, const std::vector<PlotSeries>& series_in,
          const std::vector<PlotMarker>& markers) {
  const bool logged = axes_in.x_log || axes_in.y_log;
  const PlotAxes axes = logged ? linear_axes(axes_in) : axes_in;
  std::vector<PlotSeries> logged_series;
  if (logged) logged_series = linear_series(axes_in, series_in);
  const std::vector<PlotSeries>& series = logged ? logged_series : series_in;
  ImGui::InvisibleButton(id, size);
  const ImVec2 p0 = ImGui::GetItemRectMin(), p1 = ImGui::GetItemRectMax();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float font = ImGui::GetFontSize();
  const ImU32 frame = ImGui::GetColorU32(ImGuiCol_FrameBg);
  const ImU32 grid = IM_COL32(90, 90, 100, 120);
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  dl->AddRectFilled(p0, p1, frame, 3.0f);

  // Plot area: room for tick labels on the left and the title on top.
  const ImVec2 a0(p0.x + 5.0f * font * 0.6f + 6.0f, p0.y + font + 4.0f);
  const ImVec2 a1(p1.x - 6.0f, p1.y - font - 4.0f);
  if (a1.x - a0.x < 10.0f || a1.y - a0.y < 10.0f) return;
  const Range rx = axes.x_range ? Range{axes.x_range->first, axes.x_range->second} : fit(series, true, markers);
  const auto [y_lo, y_hi] = fitted_y_range(axes, series, markers);
  const Range ry{y_lo, y_hi};
  const auto sx = [&](double x) { return a0.x + static_cast<float>((x - rx.lo) / (rx.hi - rx.lo)) * (a1.x - a0.x); };
  const auto sy = [&](double y) { return a1.y - static_cast<float>((y - ry.lo) / (ry.hi - ry.lo)) * (a1.y - a0.y); };

  // As many ticks as their labels have room for: a label is up to ~5 characters wide.
  const int x_ticks = std::clamp(static_cast<int>((a1.x - a0.x) / (3.5f * font)), 2, 6);
  const int y_ticks = std::clamp(static_cast<int>((a1.y - a0.y) / (2.2f * font)), 1, 4);
  // A log axis ticks whole decades only.
  const auto step_of = [](const Range& r, int count, bool log_axis) {
    const double step = tick_step(r, count);
    return log_axis ? std::max(1.0, std::ceil(step)) : step;
  };
  const double ystep = step_of(ry, y_ticks, axes.y_log), xstep = step_of(rx, x_ticks, axes.x_log);
  for (double v = std::ceil(ry.lo / ystep) * ystep; v <= ry.hi; v += ystep) {
    const float y = sy(v);
    dl->AddLine(ImVec2(a0.x, y), ImVec2(a1.x, y), grid);
    draw_tick_label(dl, ImVec2(p0.x + 3.0f, y - font * 0.5f), text, v, axes.y_log);
  }
  for (double v = std::ceil(rx.lo / xstep) * xstep; v <= rx.hi; v += xstep) {
    const float x = sx(v);
    dl->AddLine(ImVec2(x, a0.y), ImVec2(x, a1.y), grid);
    draw_tick_label(dl, ImVec2(x - font * 0.6f, a1.y + 2.0f), text, v, axes.x_log);
  }
  dl->AddRect(a0, a1, IM_COL32(140, 140, 150, 160));
  dl->PushClipRect(p0, p1, true);  // a long title is cut at the plot's edge, not drawn over the next
  dl->AddText(ImVec2(a0.x + 2.0f, p0.y + 2.0f), text, axes.title.c_str());
  dl->PopClipRect();
  if (!axes.x_label.empty()) {
    const ImVec2 size = ImGui::CalcTextSize(axes.x_label.c_str());
    // Inside the plot area, bottom right, clear of the tick labels and the title.
    dl->AddText(ImVec2(a1.x - size.x - 3.0f, a1.y - size.y - 2.0f), IM_COL32(170, 175, 185, 220), axes.x_label.c_str());
  }

  dl->PushClipRect(a0, a1, true);
  std::vector<ImVec2> points;
  for (const PlotSeries& s : series) {
    points.clear();
    const std::size_t n = std::min(s.x.size(), s.y.size());
    // At most about two points per pixel column: enough for the eye, cheap to draw.
    const std::size_t stride = std::max<std::size_t>(1, n / static_cast<std::size_t>(2.0f * (a1.x - a0.x) + 1));
    for (std::size_t i = 0; i < n; i += stride)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) points.emplace_back(sx(s.x[i]), sy(s.y[i]));
    if (n > 0 && (n - 1) % stride != 0 && std::isfinite(s.x[n - 1]) && std::isfinite(s.y[n - 1]))
      points.emplace_back(sx(s.x[n - 1]), sy(s.y[n - 1]));
    if (points.size() >= 2 && !s.dashed)
      dl->AddPolyline(points.data(), static_cast<int>(points.size()), s.colour, 0, s.thickness);
    if (s.dashed) draw_dashed(dl, points, s.colour, s.thickness);
  }
  for (const PlotMarker& m : markers) dl->AddCircleFilled(ImVec2(sx(m.x), sy(m.y)), m.radius, m.colour);
  if (axes.cursor_x) {
    const float x = sx(*axes.cursor_x);
    dl->AddLine(ImVec2(x, a0.y), ImVec2(x, a1.y), IM_COL32(255, 255, 255, 90));
  }
  dl->PopClipRect();

  // Legend: inside the plot area, top right, on a dark band so the lines stay legible;
  // in as many rows as the plot's width needs.
  std::vector<std::vector<const PlotSeries*>> rows(1);
  std::vector<float> widths(1, 0.0f);
  const float room = a1.x - a0.x - 4.0f;
  for (const PlotSeries& it : series) {
    if (it.label.empty()) continue;
    const float w = ImGui::CalcTextSize(it.label.c_str()).x + 8.0f;
    if (!rows.back().empty() && widths.back() + w > room) {
      rows.emplace_back();
      widths.push_back(0.0f);
    }
    rows.back().push_back(&it);
    widths.back() += w;
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].empty()) continue;
    float x = a1.x - widths[r] - 2.0f;
    const float y = a0.y + 2.0f + static_cast<float>(r) * (font + 2.0f);
    dl->AddRectFilled(ImVec2(x - 2.0f, y - 1.0f), ImVec2(a1.x - 1.0f, y + font + 1.0f), IM_COL32(20, 22, 28, 200));
    for (const PlotSeries* it : rows[r]) {
      dl->AddText(ImVec2(x + 2.0f, y), it->colour, it->label.c_str());
      x += ImGui::CalcTextSize(it->label.c_str()).x + 8.0f;
    }
  }
}

}  // namespace has::studio
