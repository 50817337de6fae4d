#include "app/sweep_figures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "plot/figure.h"

namespace has {
namespace {

using sweep::CaseResult;
using sweep::CaseStatus;
using sweep::MergedSweep;

// A terminal error of exactly 0 would have no logarithm: it is shown at 1e-16, far
// below any error a double-precision plan reaches.
double log_error(double e) { return std::log10(std::max(e, 1e-16)); }

std::size_t axis_index(const MergedSweep& s, const std::string& name) {
  const auto it = std::find(s.axis_names.begin(), s.axis_names.end(), name);
  if (it == s.axis_names.end()) throw std::runtime_error("no axis \"" + name + "\" in this sweep");
  return static_cast<std::size_t>(it - s.axis_names.begin());
}

// Up to 7 groups of the colour axis: its distinct values, or 7 ranges of equal count.
std::vector<std::string> colour_groups(const MergedSweep& s, std::size_t axis, std::vector<int>* group_of) {
  std::set<std::string> distinct;
  for (const CaseResult& c : s.cases) distinct.insert(c.axis_values[axis]);
  std::vector<std::string> labels;
  group_of->assign(s.cases.size(), 0);
  if (distinct.size() <= 7) {
    std::vector<std::string> values(distinct.begin(), distinct.end());
    std::stable_sort(values.begin(), values.end(), [](const std::string& a, const std::string& b) {
      char *ea = nullptr, *eb = nullptr;  // numbers in numeric order, text after them
      const double x = std::strtod(a.c_str(), &ea), y = std::strtod(b.c_str(), &eb);
      const bool na = !a.empty() && *ea == '\0', nb = !b.empty() && *eb == '\0';
      return na && nb ? x < y : na && !nb;
    });
    for (std::size_t k = 0; k < s.cases.size(); ++k)
      (*group_of)[k] = static_cast<int>(std::find(values.begin(), values.end(), s.cases[k].axis_values[axis]) - values.begin());
    for (const std::string& v : values) labels.push_back(s.axis_names[axis] + " = " + v);
    return labels;
  }
  std::vector<double> sorted;
  for (const CaseResult& c : s.cases) sorted.push_back(sweep::axis_number(s, c, s.axis_names[axis]));
  std::sort(sorted.begin(), sorted.end());
  std::array<double, 8> edges;
  for (int g = 0; g <= 7; ++g) edges[g] = sorted[std::min(sorted.size() - 1, g * sorted.size() / 7)];
  edges[7] = sorted.back();
  for (std::size_t k = 0; k < s.cases.size(); ++k) {
    const double v = sweep::axis_number(s, s.cases[k], s.axis_names[axis]);
    int g = 0;
    while (g < 6 && v >= edges[g + 1]) ++g;
    (*group_of)[k] = g;
  }
  char text[96];
  for (int g = 0; g < 7; ++g) {
    std::snprintf(text, sizeof text, "%s in [%.4g, %.4g%s", s.axis_names[axis].c_str(), edges[g], edges[g + 1],
                  g == 6 ? "]" : ")");
    labels.push_back(text);
  }
  return labels;
}

// A perceptually ordered dark-blue-to-yellow scale (viridis' five anchor colours),
// linearly interpolated, as a MathGL colour.
std::string scale_colour(double u) {
  static const std::array<std::array<double, 3>, 5> anchors = {
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  u = std::clamp(u, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(u));
  const double t = u - k;
  char text[16];
  int rgb[3];
  for (int c = 0; c < 3; ++c) rgb[c] = static_cast<int>(std::lround(anchors[k][c] + t * (anchors[k + 1][c] - anchors[k][c])));
  std::snprintf(text, sizeof text, "{x%02X%02X%02X}", rgb[0], rgb[1], rgb[2]);
  return text;
}

// Each distinct value's cell: from the midpoint to its lower neighbour to the
// midpoint to its upper one (half a neighbour's gap at the ends).
std::vector<std::pair<double, double>> cell_edges(const std::vector<double>& v) {
  std::vector<std::pair<double, double>> e(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double below = k > 0 ? 0.5 * (v[k] - v[k - 1]) : 0.5 * (v[1] - v[0]);
    const double above = k + 1 < v.size() ? 0.5 * (v[k + 1] - v[k]) : 0.5 * (v[k] - v[k - 1]);
    e[k] = {v[k] - below, v[k] + above};
  }
  return e;
}

}  // namespace

std::vector<std::pair<double, double>> pareto_front(std::vector<std::pair<double, double>> points) {
  std::sort(points.begin(), points.end());
  std::vector<std::pair<double, double>> front;
  for (const auto& p : points)
    if (front.empty() || p.second < front.back().second) front.push_back(p);
  return front;
}

void write_pareto_png(const MergedSweep& s, const std::string& colour_axis, const std::string& path) {
  const std::size_t axis = axis_index(s, colour_axis);
  std::vector<int> group;
  const std::vector<std::string> labels = colour_groups(s, axis, &group);
  plot::Figure fig;
  fig.width = 1600;
  fig.height = 700;
  fig.cols = 2;
  fig.title = "Energy against accuracy, coloured by " + colour_axis;
  std::size_t ok = 0;
  for (int panel = 0; panel < 2; ++panel) {
    plot::Panel p;
    p.title = panel == 0 ? "motor effort Um" : "valve effort Ua";
    p.x_label = panel == 0 ? "Um" : "Ua";
    p.y_label = "log10 |theta_N - theta_des| [rad]";
    std::vector<plot::Series> groups(labels.size());
    std::vector<std::pair<double, double>> all;
    for (std::size_t g = 0; g < labels.size(); ++g) groups[g].label = labels[g], groups[g].points = true;
    for (std::size_t k = 0; k < s.cases.size(); ++k) {
      const CaseResult& c = s.cases[k];
      const double x = panel == 0 ? c.Um : c.Ua;
      if (c.status != CaseStatus::kOk || !std::isfinite(x) || !std::isfinite(c.terminal_error)) continue;
      groups[group[k]].x.push_back(x);
      groups[group[k]].y.push_back(log_error(c.terminal_error));
      all.emplace_back(x, log_error(c.terminal_error));
    }
    ok = all.size();
    plot::Series front{"Pareto front", {}, {}, "k-2", false};
    for (const auto& [x, y] : pareto_front(all)) front.x.push_back(x), front.y.push_back(y);
    for (plot::Series& g : groups)
      if (!g.x.empty()) p.series.push_back(std::move(g));
    if (!front.x.empty()) p.series.push_back(std::move(front));
    fig.panels.push_back(std::move(p));
  }
  if (ok == 0) throw std::runtime_error(path + ": no successful case to draw");
  plot::write_png(fig, path);
}

std::string write_heat_map_png(const MergedSweep& s, const std::string& x_axis, const std::string& y_axis,
                               const std::string& path) {
  std::set<double> xs, ys;
  std::map<std::pair<double, double>, double> best;  // the cheapest cost per cell
  for (const CaseResult& c : s.cases) {
    const double x = sweep::axis_number(s, c, x_axis), y = sweep::axis_number(s, c, y_axis);
    if (std::isnan(x) || std::isnan(y)) return "axis \"" + (std::isnan(x) ? x_axis : y_axis) + "\" is not numeric";
    xs.insert(x), ys.insert(y);
    if (c.status != CaseStatus::kOk || !std::isfinite(c.cost)) continue;
    auto [it, fresh] = best.emplace(std::make_pair(x, y), c.cost);
    if (!fresh) it->second = std::min(it->second, c.cost);
  }
  if (xs.size() < 2 || ys.size() < 2) return "a heat map needs at least two values on each axis";
  if (best.empty()) return "no successful case";
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& [cell, cost] : best) lo = std::min(lo, cost), hi = std::max(hi, cost);
  const std::vector<double> xv(xs.begin(), xs.end()), yv(ys.begin(), ys.end());
  const auto xe = cell_edges(xv), ye = cell_edges(yv);
  plot::Panel p;
  char title[160];
  std::snprintf(title, sizeof title, "cost (cheapest over the other axes): dark %.4g to yellow %.4g, grey: failed", lo, hi);
  p.title = title;
  p.x_label = x_axis;
  p.y_label = y_axis;
  p.legend = false;
  for (std::size_t i = 0; i < xv.size(); ++i)
    for (std::size_t j = 0; j < yv.size(); ++j) {
      const auto it = best.find({xv[i], yv[j]});
      const std::string colour = it == best.end() ? "{xBBBBBB}" : scale_colour(hi > lo ? (it->second - lo) / (hi - lo) : 0.5);
      p.cells.push_back({xe[i].first, xe[i].second, ye[j].first, ye[j].second, colour});
    }
  p.x_range = plot::Range{xe.front().first, xe.back().second};
  p.y_range = plot::Range{ye.front().first, ye.back().second};
  plot::Figure fig;
  fig.width = 1000;
  fig.height = 850;
  fig.panels.push_back(std::move(p));
  plot::write_png(fig, path);
  return {};
}

}  // namespace has
