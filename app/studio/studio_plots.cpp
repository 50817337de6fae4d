#include "app/studio/studio_plots.h"

#include <algorithm>
#include <cstdio>

#include "app/studio/fixed_window.h"
#include "app/studio/plot_widget.h"
#include "model/reference_dynamics.h"

namespace has::studio {
namespace {

// Colours shared with the 3D view and the overlays: plan blue, executed orange;
// muscles orange, motor green.
constexpr ImU32 kPlan = IM_COL32(90, 150, 255, 255);
constexpr ImU32 kMpcPlan = IM_COL32(150, 200, 255, 170);
constexpr ImU32 kExecuted = IM_COL32(255, 140, 40, 255);
constexpr ImU32 kMuscleColour = IM_COL32(255, 130, 50, 255);
constexpr ImU32 kMuscle2Colour = IM_COL32(255, 210, 70, 255);
constexpr ImU32 kMotorColour = IM_COL32(70, 220, 110, 255);
constexpr ImU32 kSetColours[3] = {IM_COL32(70, 220, 110, 255), IM_COL32(255, 110, 170, 255),
                                  IM_COL32(190, 130, 255, 255)};

// The least each time course's y axis covers (plot_widget.h), so noise stays flat: the
// controls their box (ctrlrange: valves [0, 1], motor [-1, 1]); pressures [0, 1] (the
// muscles' force peaks at P = 2/3); at least 0.2 rad of angle, 1 rad/s of velocity and
// 1 N m of torque around the data (a few per cent of Case 1's swing, of the muscles'
// 15 N m).
struct SignalScale {
  std::optional<std::pair<double, double>> include;
  double min_span = 0.0;
};
const SignalScale kAngleScale{std::nullopt, 0.2};
const SignalScale kVelocityScale{std::nullopt, 1.0};
const SignalScale kTorqueScale{std::nullopt, 1.0};
const SignalScale kPressureScale{std::make_pair(0.0, 1.0), 0.0};

SignalScale control_scale(const ControlBounds& box, int k) {
  return {std::make_pair(box.lower[k], box.upper[k]), 0.0};
}

ImU32 faded(ImU32 c) { return (c & 0x00FFFFFFu) | (110u << IM_COL32_A_SHIFT); }

// What a plot needs of one trajectory.
struct Courses {
  std::vector<double> t, theta, omega, p1, p2, vv1, vv2, vm, tau_a, tau_m;
};

Courses of_plan(const Trajectory& plan, double dt, int offset, const PlantParameters& p) {
  Courses c;
  for (std::size_t k = 0; k < plan.states.size(); ++k) {
    const State& x = plan.states[k];
    const JointTorques tq = joint_torques(p, x);
    c.t.push_back((offset + static_cast<double>(k)) * dt);
    c.theta.push_back(x[kTheta]);
    c.omega.push_back(x[kOmega]);
    c.p1.push_back(x[kP1]);
    c.p2.push_back(x[kP2]);
    c.tau_a.push_back(tq.tau_a);
    c.tau_m.push_back(tq.tau_m);
    // Controls hold over a step; the last state has none: repeat the last control.
    const Control& u = plan.controls[std::min(k, plan.controls.size() - 1)];
    c.vv1.push_back(u[kValve1]);
    c.vv2.push_back(u[kValve2]);
    c.vm.push_back(u[kMotor]);
  }
  return c;
}

Courses of_run(const std::vector<ExecutedStep>& history) {
  Courses c;
  for (const ExecutedStep& s : history) {
    c.t.push_back(s.t);
    c.theta.push_back(s.x[kTheta]);
    c.omega.push_back(s.x[kOmega]);
    c.p1.push_back(s.x[kP1]);
    c.p2.push_back(s.x[kP2]);
    c.vv1.push_back(s.u[kValve1]);
    c.vv2.push_back(s.u[kValve2]);
    c.vm.push_back(s.u[kMotor]);
    c.tau_a.push_back(s.torques.tau_a);
    c.tau_m.push_back(s.torques.tau_m);
  }
  return c;
}

PlotSeries series(std::string label, const std::vector<double>& x, const std::vector<double>& y,
                  ImU32 colour, float thickness) {
  return PlotSeries{std::move(label), x, y, colour, thickness};
}

}  // namespace

PlotSeries reference_series(const PublishedPlan& plan, double dt, double t_end) {
  PlotSeries line{"", {}, {}, kReferenceColour, 1.5f, true};  // named in the window title
  const OptimalControlProblem& problem = plan.request.problem;
  if (!problem.tracks()) return line;
  for (int k = 0; k <= problem.horizon; ++k) {
    line.x.push_back(k * dt);
    line.y.push_back(problem.cost.reference(k)[kTheta]);
  }
  if (t_end > line.x.back()) {
    line.x.push_back(t_end);
    line.y.push_back(line.y.back());
  }
  return line;
}

// tau_a and tau_m's power per bin on log-log axes (bin 0, the mean at 0 Hz, has no place
// on a log axis), round-off bins drawn at log_plot_floor, and the
// crossover frequency as a vertical line named in the title.
void StudioPlots::draw_spectrum(const StudioSession& session, ImVec2 size) {
  const LiveSimulation& sim = session.sim();
  const PlantParameters& p = plant(session);
  const std::optional<PlanSpectra>& s =
      spectra_.get(sim.started() ? sim.setup().plan : nullptr, sim.dt(), p, plant_generation_);
  PlotAxes axes;
  axes.x_label = "f [Hz]";
  axes.x_log = axes.y_log = true;
  std::vector<PlotSeries> lines;
  if (!s) {
    axes.title = "power: no plan";
    plot("##spectrum", size, axes, lines);
    return;
  }
  const analysis::TorqueSpectra& sp = s->spectra;
  const double floor = log_plot_floor(sp);
  const auto binned = [&](const char* label, const std::vector<double>& power, ImU32 colour) {
    PlotSeries line{label, {}, {}, colour, 1.8f};
    for (std::size_t k = 1; k < power.size(); ++k) {
      line.x.push_back(sp.frequency[k]);
      line.y.push_back(std::max(power[k], floor));
    }
    return line;
  };
  lines.push_back(binned("tau_a", sp.power_a, kMuscleColour));
  lines.push_back(binned("tau_m", sp.power_m, kMotorColour));
  char title[96];
  if (const auto& fc = s->crossover.frequency_hz; fc && *fc > 0.0) {
    lines.push_back({"", {*fc, *fc}, {floor, floor / analysis::kNegligiblePower}, IM_COL32(235, 235, 235, 220), 1.2f, true});
    std::snprintf(title, sizeof title, "power, f_c %.3g Hz", *fc);
  } else if (fc) {
    std::snprintf(title, sizeof title, "power, f_c 0 (motor)");  // the motor leads at every f
  } else {
    std::snprintf(title, sizeof title, "power, no f_c");
  }
  axes.title = title;
  plot("##spectrum", size, axes, lines);
}

const PlantParameters& StudioPlots::plant(const StudioSession& session) {
  if (plant_generation_ != session.plant_generation()) {
    plant_ = read_plant_parameters(session.plant_model());
    plant_generation_ = session.plant_generation();
  }
  return plant_;
}

void StudioPlots::draw(const StudioSession& session, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  const ImGuiWindowFlags flags = kFixedWindowFlags | ImGuiWindowFlags_NoScrollbar;
  if (!ImGui::Begin("Plots: plan (blue; pale by signal), MPC plan (light blue), this trial (orange), reference (cyan, dashed)", nullptr, flags)) {
    ImGui::End();
    return;
  }
  const LiveSimulation& sim = session.sim();
  const PlantParameters& p = plant(session);
  const ControlBounds box = read_control_bounds(session.plant_model());
  Courses plan, mpc, run;
  bool has_mpc = false;
  // The time axis: the whole trial when it is short (steady, like the paper's figures),
  // else the last kWindow seconds, scrolling.
  constexpr double kWindow = 10.0;
  const double duration = session.settings().run.duration_s;
  double t_end = std::min(duration, kWindow);
  if (sim.started()) {
    plan = of_plan(sim.setup().plan->result.best.plan, sim.dt(), 0, p);
    if (&sim.active_plan() != &sim.setup().plan->result.best.plan) {
      mpc = of_plan(sim.active_plan(), sim.dt(), sim.active_offset(), p);
      has_mpc = true;
    }
    run = of_run(sim.history());
    t_end = std::max({t_end, plan.t.empty() ? 0.0 : plan.t.back(), sim.time()});
  }
  const std::optional<double> now = sim.started() ? std::optional<double>(sim.time()) : std::nullopt;

  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float phase_w = std::min(avail.y * 1.25f, avail.x * 0.27f);
  const float spectrum_w = std::min(avail.y * 1.25f, avail.x * 0.22f);
  const float courses_w = avail.x - phase_w - spectrum_w - 2.0f * spacing;
  const float cell_w = (courses_w - 2.0f * spacing) / 3.0f;
  const float cell_h = (avail.y - ImGui::GetStyle().ItemSpacing.y) / 2.0f;
  const ImVec2 cell(std::max(cell_w, 40.0f), std::max(cell_h, 30.0f));

  const auto course = [&](const char* id, const char* title, const SignalScale& scale,
                          std::vector<PlotSeries> lines) {
    PlotAxes axes;
    axes.title = title;
    axes.x_label = "t [s]";
    axes.x_range = std::make_pair(std::max(0.0, t_end - kWindow), t_end);
    axes.y_include = scale.include;
    axes.y_min_span = scale.min_span;
    axes.cursor_x = now;
    plot(id, cell, axes, lines);
  };
  const auto planned_and_run = [&](const std::vector<double>& planned, const std::vector<double>& mpc_line,
                                   const std::vector<double>& executed) {
    // The window's title says which is which; a legend would cover the small plots.
    std::vector<PlotSeries> lines = {series("", plan.t, planned, kPlan, 1.2f)};
    if (has_mpc) lines.push_back(series("", mpc.t, mpc_line, kMpcPlan, 1.2f));
    lines.push_back(series("", run.t, executed, kExecuted, 2.0f));
    return lines;
  };

  ImGui::BeginGroup();
  std::vector<PlotSeries> angle = planned_and_run(plan.theta, mpc.theta, run.theta);
  if (sim.started()) {
    PlotSeries reference = reference_series(*sim.setup().plan, sim.dt(), t_end);
    if (!reference.x.empty()) angle.insert(angle.begin(), std::move(reference));
  }
  course("##theta", "theta [rad]", kAngleScale, std::move(angle));
  ImGui::SameLine();
  course("##omega", "omega [rad/s]", kVelocityScale, planned_and_run(plan.omega, mpc.omega, run.omega));
  ImGui::SameLine();
  course("##tau", "torque [N m]", kTorqueScale,
         {series("", plan.t, plan.tau_a, faded(kMuscleColour), 1.2f), series("", plan.t, plan.tau_m, faded(kMotorColour), 1.2f),
          series("tau_a", run.t, run.tau_a, kMuscleColour, 2.0f), series("tau_m", run.t, run.tau_m, kMotorColour, 2.0f)});
  course("##vm", "motor vm", control_scale(box, kMotor), planned_and_run(plan.vm, mpc.vm, run.vm));
  ImGui::SameLine();
  course("##vv", "valves", control_scale(box, kValve1),
         {series("", plan.t, plan.vv1, faded(kMuscleColour), 1.2f), series("", plan.t, plan.vv2, faded(kMuscle2Colour), 1.2f),
          series("vv1", run.t, run.vv1, kMuscleColour, 2.0f), series("vv2", run.t, run.vv2, kMuscle2Colour, 2.0f)});
  ImGui::SameLine();
  course("##p", "pressures", kPressureScale,
         {series("", plan.t, plan.p1, faded(kMuscleColour), 1.2f), series("", plan.t, plan.p2, faded(kMuscle2Colour), 1.2f),
          series("P1", run.t, run.p1, kMuscleColour, 2.0f), series("P2", run.t, run.p2, kMuscle2Colour, 2.0f)});
  ImGui::EndGroup();
  ImGui::SameLine();
  draw_spectrum(session, ImVec2(spectrum_w, avail.y));
  ImGui::SameLine();

  // The phase plane of Fig. 3.
  std::vector<PlotSeries> phase;
  const Comparison& comparison = session.comparison();
  for (int i = 0; i < 3; ++i) {
    if (const auto cp = comparison.plan(i)) {
      const Courses c = of_plan(cp->result.best.plan, sim.dt(), 0, p);
      phase.push_back(series(std::string(to_string(Comparison::kSets[i])), c.theta, c.omega, kSetColours[i], 1.8f));
      phase.back().dashed = true;  // told apart from the plan (solid blue) and the run
    }
  }
  phase.push_back(series("plan", plan.theta, plan.omega, kPlan, 1.5f));
  if (has_mpc) phase.push_back(series("", mpc.theta, mpc.omega, kMpcPlan, 1.2f));
  phase.push_back(series("run", run.theta, run.omega, kExecuted, 2.0f));
  std::vector<PlotMarker> markers;
  const Scenario& s = session.settings();
  markers.push_back({s.x0[kTheta], s.x0[kOmega], IM_COL32(230, 230, 230, 255), 4.0f});
  markers.push_back({s.x_des[kTheta], s.x_des[kOmega], IM_COL32(235, 40, 40, 255), 5.0f});
  if (sim.started()) {
    const State x = sim.state();
    markers.push_back({x[kTheta], x[kOmega], kExecuted, 4.0f});
  }
  PlotAxes axes;
  axes.title = "phase plane (theta, omega)";
  plot("##phase", ImVec2(phase_w, avail.y), axes, phase, markers);
  ImGui::End();
}

}  // namespace has::studio
