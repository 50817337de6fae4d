#include "app/reproduce_figures.h"

#include "plot/figure.h"

namespace has {
namespace {

const char* set_label(ActuatorSet set) {
  switch (set) {
    case ActuatorSet::kMotorOnly: return "Motor";
    case ActuatorSet::kPneumaticOnly: return "Pneumatic";
    case ActuatorSet::kHybrid: return "P-E hybrid";
  }
  return "";
}

const char* set_style(ActuatorSet set) {
  switch (set) {
    case ActuatorSet::kMotorOnly: return "b-2";
    case ActuatorSet::kPneumaticOnly: return "g-2";
    case ActuatorSet::kHybrid: return "r-3";
  }
  return "";
}

const ReproducedRun& hybrid_of(const std::vector<ReproducedRun>& runs, int which) {
  for (const ReproducedRun& r : runs) if (r.which == which && r.set == ActuatorSet::kHybrid) return r;
  throw std::runtime_error("no hybrid run for case " + std::to_string(which));
}

std::vector<double> times(const PlanOutcome& p, int count) {
  std::vector<double> t(count);
  for (int k = 0; k < count; ++k) t[k] = k * p.scenario.dt;
  return t;
}

// Maximal runs of steps where either valve is above kPneumaticActiveVoltage.
std::vector<plot::Span> pneumatic_spans(const PlanOutcome& p) {
  std::vector<plot::Span> spans;
  const std::vector<Control>& u = p.result.best.plan.controls;
  const double dt = p.scenario.dt;
  for (size_t k = 0; k < u.size(); ++k) {
    const bool active = u[k][kValve1] > kPneumaticActiveVoltage || u[k][kValve2] > kPneumaticActiveVoltage;
    if (!active) continue;
    if (!spans.empty() && spans.back().x_end >= k * dt - 1e-12) spans.back().x_end = (k + 1) * dt;
    else spans.push_back({k * dt, (k + 1) * dt});
  }
  return spans;
}

plot::Panel phase_plane(const std::vector<ReproducedRun>& runs, int which) {
  plot::Panel panel;
  panel.title = which == 1 ? "(a) Case 1" : "(b) Case 2";
  panel.x_label = "theta [rad]";
  panel.y_label = "omega [rad/s]";
  for (const ReproducedRun& r : runs) {
    if (r.which != which) continue;
    plot::Series s{set_label(r.set), {}, {}, set_style(r.set)};
    for (const State& x : r.plan.result.best.plan.states) {
      s.x.push_back(x[kTheta]);
      s.y.push_back(x[kOmega]);
    }
    panel.series.push_back(std::move(s));
  }
  const State& target = runs.front().plan.scenario.x_des;
  panel.markers.push_back({target[kTheta], target[kOmega], "target"});
  return panel;
}

// One time-course panel: `value(k)` over the states (or controls) of the hybrid plan.
template <typename Value>
plot::Panel course(const PlanOutcome& p, int count, const std::string& title,
                   const std::string& y_label, Value value) {
  plot::Panel panel;
  panel.title = title;
  panel.y_label = y_label;
  panel.legend = false;
  panel.shaded = pneumatic_spans(p);
  plot::Series s{"", times(p, count), std::vector<double>(count), "k-2"};
  for (int k = 0; k < count; ++k) s.y[k] = value(k);
  panel.series.push_back(std::move(s));
  return panel;
}

}  // namespace

void draw_phase_planes(const std::vector<ReproducedRun>& runs, const std::string& path) {
  plot::Figure fig;
  fig.width = 1400;
  fig.height = 620;
  fig.rows = 1;
  fig.cols = 2;
  fig.title = "Fig. 3: phase-plane trajectories of the three actuator sets";
  fig.panels = {phase_plane(runs, 1), phase_plane(runs, 2)};
  plot::write_png(fig, path);
}

void draw_time_courses(const std::vector<ReproducedRun>& runs, const std::string& path) {
  plot::Figure fig;
  fig.width = 1400;
  fig.height = 1500;
  fig.rows = 5;
  fig.cols = 2;
  fig.title = "Fig. 4: the hybrid's time courses (grey: pneumatic active)";
  std::vector<plot::Panel> columns[2];
  for (int which : {1, 2}) {
    const PlanOutcome& p = hybrid_of(runs, which).plan;
    const std::vector<State>& x = p.result.best.plan.states;
    const std::vector<Control>& u = p.result.best.plan.controls;
    const int nx = static_cast<int>(x.size()), nu = static_cast<int>(u.size());
    const std::string c = "Case " + std::to_string(which) + ": ";
    auto& col = columns[which - 1];
    col.push_back(course(p, nx, c + "joint angle", "theta [rad]", [&](int k) { return x[k][kTheta]; }));
    col.push_back(course(p, nx, c + "velocity", "omega [rad/s]", [&](int k) { return x[k][kOmega]; }));
    col.push_back(course(p, nu, c + "motor voltage", "vm [V]", [&](int k) { return u[k][kMotor]; }));
    col.push_back(course(p, nu, c + "valve 1", "vv1 [V]", [&](int k) { return u[k][kValve1]; }));
    col.push_back(course(p, nu, c + "valve 2", "vv2 [V]", [&](int k) { return u[k][kValve2]; }));
  }
  for (int row = 0; row < 5; ++row) {
    fig.panels.push_back(columns[0][row]);
    fig.panels.push_back(columns[1][row]);
  }
  // The time axis is shared: label it on the bottom row only, so the frames keep room.
  fig.panels[8].x_label = fig.panels[9].x_label = "t [s]";
  // Fixed ranges for the controls, as in the paper, so that flat lines read as such.
  for (int row = 2; row < 5; ++row) {
    for (int col = 0; col < 2; ++col) {
      fig.panels[row * 2 + col].y_range = row == 2 ? plot::Range{-1.1, 1.1} : plot::Range{-0.05, 1.05};
    }
  }
  plot::write_png(fig, path);
}

}  // namespace has
