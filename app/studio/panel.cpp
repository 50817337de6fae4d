#include "app/studio/panel.h"

#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "engine/trajectory.h"

namespace has::studio {
namespace {

const char* const kStateNames[kStateDim] = {"theta", "omega", "P1", "P2", "i"};
const char* const kControlNames[kControlDim] = {"vv1", "vv2", "vm"};
const ImVec4 kErrorColour(1.0f, 0.42f, 0.38f, 1.0f);
const ImVec4 kDimColour(0.65f, 0.68f, 0.72f, 1.0f);

std::string fmt(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// A logarithmic slider for a weight; ImGui's logarithmic sliders include 0 in the range.
bool weight_slider(const char* label, double* v, double max) {
  const double lo = 0.0;
  return ImGui::SliderScalar(label, ImGuiDataType_Double, v, &lo, &max, "%.4g",
                             ImGuiSliderFlags_Logarithmic);
}

template <int N>
bool vector_drags(const char* id, Eigen::Matrix<double, N, 1>* v, const char* const names[],
                  float speed, const double* lows = nullptr) {
  bool changed = false;
  ImGui::PushID(id);
  const float w = (ImGui::GetContentRegionAvail().x - (N - 1) * ImGui::GetStyle().ItemSpacing.x) / N;
  for (int k = 0; k < N; ++k) {
    ImGui::PushID(k);
    if (k > 0) ImGui::SameLine();
    ImGui::SetNextItemWidth(w);
    double value = (*v)[k];
    const double lo = lows ? lows[k] : -1e9, hi = 1e9;
    if (ImGui::DragScalar("##v", ImGuiDataType_Double, &value, speed, &lo, &hi, "%.3f")) {
      (*v)[k] = value;
      changed = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (drag, or double-click to type)", names[k]);
    ImGui::PopID();
  }
  ImGui::PopID();
  return changed;
}

template <typename Enum>
bool radio(const char* label, Enum* value, Enum option) {
  if (!ImGui::RadioButton(label, *value == option)) return false;
  *value = option;
  return true;
}

}  // namespace

PanelRequests StudioPanel::draw(StudioSession& session, PanelState& state, ImVec2 pos, ImVec2 size) {
  PanelRequests requests;
  if (base_generation_ != session.model_generation()) {
    base_ = read_plant_parameters(session.model());
    base_generation_ = session.model_generation();
  }
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
  if (!ImGui::Begin("Hybrid Actuator Studio", nullptr, flags)) {
    ImGui::End();
    return requests;
  }
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  status(session, state);
  plan_section(session, state);
  run_section(session, state);  // applies its own edits
  Scenario next = session.settings();
  task_section(state, next);
  cost_section(state, next);
  plant_section(session, state, next);
  disturbance_section(state, next);
  // One apply per frame for every edit above: refused edits show as the error and
  // leave the settings as they were.
  if (!same_scenario(next, session.settings())) session.apply(next);
  files_section(session, state, requests);
  view_section(state);
  ImGui::PopItemWidth();
  ImGui::End();
  return requests;
}

bool StudioPanel::header(PanelState& state, const char* name, const char* label, bool default_open) {
  if (const auto it = state.open_sections.find(name); it != state.open_sections.end()) {
    ImGui::SetNextItemOpen(it->second, ImGuiCond_Always);
    state.open_sections.erase(it);
  }
  return ImGui::CollapsingHeader(label, default_open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
}

void StudioPanel::status(StudioSession& session, PanelState& state) {
  ImGui::TextColored(kDimColour, "%s", session.model_path().c_str());
  ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 70.0f);
  if (state.offscreen) ImGui::TextColored(kDimColour, "offscreen");
  else ImGui::Text("%5.1f fps", state.fps);
  if (!session.error().empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "%s", session.error().c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::SmallButton("dismiss")) session.clear_error();
  } else if (!session.message().empty()) {
    ImGui::TextColored(kDimColour, "%s", session.message().c_str());
  }
  if (!state.recording_text.empty()) ImGui::TextColored(kErrorColour, "%s", state.recording_text.c_str());
}

void StudioPanel::plan_section(StudioSession& session, PanelState& state) {
  if (!header(state, "plan", "Plan", true)) return;
  if (ImGui::Button("Re-plan (R)")) session.replan();
  PlannerOptions o = session.planner_options();
  bool changed = false;
  ImGui::SameLine();
  changed |= ImGui::Checkbox("auto", &o.auto_replan);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("escape optima", &o.escape);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("plan_best: continuation of the slack flag and several starts;\noff: one ILQG solve from zero controls");
  changed |= ImGui::SliderInt("ILQG iterations", &o.max_iterations, 1, 1000, "%d", ImGuiSliderFlags_Logarithmic);
  if (changed) session.set_planner_options(o);

  const char* status = session.plan_pending() ? "planning..." : session.plan_stale() ? "settings changed: re-plan" : "ready";
  ImGui::Text("planner: %s", status);
  if (const auto plan = session.plan()) {
    const IlqgResult& best = plan->result.best;
    const ControlTotals totals = control_totals(best.plan.controls);
    ImGui::Text("plan #%llu  %s  cost %.4g", static_cast<unsigned long long>(plan->request_id),
                std::string(to_string(plan->request.problem.actuators)).c_str(), best.cost);
    ImGui::Text("%d iterations, %s", best.iterations, std::string(to_string(best.termination)).c_str());
    ImGui::Text("solve %.1f ms, %.1f ms with all %zu starts", best.solve_ms, plan->result.total_ms,
                plan->result.starts.size());
    ImGui::Text("best start: %s", plan->result.best_start.c_str());
    ImGui::Text("Table III:  Um = %.1f   Ua = %.1f", totals.Um, totals.Ua);
  }
  if (ImGui::Button("Overlay the three actuator sets")) session.compare();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("motor, pneumatic and hybrid plans for this start,\nsolved in the background, drawn in the phase plane");
  const Comparison& c = session.comparison();
  if (c.requested()) {
    for (int i = 0; i < 3; ++i) {
      const auto p = c.plan(i);
      const std::string set(to_string(Comparison::kSets[i]));
      if (!p) {
        ImGui::TextColored(kDimColour, "  %-9s planning...", set.c_str());
        continue;
      }
      const ControlTotals t = control_totals(p->result.best.plan.controls);
      ImGui::Text("  %-9s cost %-8.3g Um %6.1f  Ua %5.1f", set.c_str(), p->result.best.cost, t.Um, t.Ua);
    }
  }
}

void StudioPanel::run_section(StudioSession& session, PanelState& state) {
  if (!header(state, "run", "Run", true)) return;
  Scenario next = session.settings();
  RunMode& mode = next.run.mode;
  radio("open loop", &mode, RunMode::kOpenLoop);
  ImGui::SameLine();
  radio("feedback", &mode, RunMode::kFeedback);
  ImGui::SameLine();
  radio("MPC", &mode, RunMode::kMpc);
  if (mode == RunMode::kMpc) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70.0f);
    ImGui::SliderInt("steps##every", &next.run.replan_every, 1, 50);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("MPC re-plans every this many control steps");
  }
  if (ImGui::Button(session.paused ? "Resume (space)" : "Pause (space)")) session.paused = !session.paused;
  ImGui::SameLine();
  if (ImGui::Button("Reset (bksp)")) session.reset();
  ImGui::SameLine();
  if (ImGui::Button("Step (->)")) session.step_once();
  ImGui::SameLine();
  ImGui::Checkbox("loop", &session.loop);
  const double lo = 0.05, hi = 4.0;
  ImGui::SliderScalar("speed (+/-)", ImGuiDataType_Double, &session.speed, &lo, &hi, "%.2fx",
                      ImGuiSliderFlags_Logarithmic);
  const double dlo = 0.1, dhi = 30.0;
  ImGui::SliderScalar("trial length [s]", ImGuiDataType_Double, &next.run.duration_s, &dlo, &dhi, "%.2f",
                      ImGuiSliderFlags_Logarithmic);
  const LiveSimulation& sim = session.sim();
  if (sim.started()) {
    const State x = sim.state();
    ImGui::Text("t = %.2f s   theta %.3f   omega %.3f", sim.time(), x[kTheta], x[kOmega]);
    if (sim.setup().mode == RunMode::kMpc) {
      const MpcStats& m = sim.mpc_stats();
      ImGui::Text("MPC: %d re-plans, solve %.1f ms mean, %.1f max", m.replans, m.mean_solve_ms, m.max_solve_ms);
    }
  }
  ImGui::TextColored(kDimColour, "%s", state.selected.empty() ? "double-click the link, Ctrl+drag to push it"
                                                             : ("selected: " + state.selected + " (Ctrl+drag to push)").c_str());
  if (!same_scenario(next, session.settings())) session.apply(next);
}

void StudioPanel::task_section(PanelState& state, Scenario& next) {
  if (!header(state, "task", "Task", true)) return;
  ImGui::Text("actuators");
  ImGui::SameLine();
  radio("motor", &next.actuators, ActuatorSet::kMotorOnly);
  ImGui::SameLine();
  radio("pneumatic", &next.actuators, ActuatorSet::kPneumaticOnly);
  ImGui::SameLine();
  radio("hybrid", &next.actuators, ActuatorSet::kHybrid);

  ImGui::Text("start x0");
  ImGui::SameLine();
  for (int which : {1, 2}) {
    if (which == 2) ImGui::SameLine();
    if (ImGui::SmallButton(which == 1 ? "Case 1" : "Case 2")) {
      next.x0 = paper_case(which).x0;
      if (next.name.empty() || next.name == "case1" || next.name == "case2") next.name = paper_case(which).name;
    }
  }
  ImGui::SameLine();
  ImGui::TextColored(kDimColour, "theta omega P1 P2 i");
  const double lows[kStateDim] = {-1e9, -1e9, 0.0, 0.0, -1e9};
  vector_drags("x0", &next.x0, kStateNames, 0.01f, lows);
  ImGui::Text("target x_des");
  vector_drags("x_des", &next.x_des, kStateNames, 0.01f);

  const double hlo = next.dt, hhi = 5.0;
  double horizon = next.horizon_s;
  if (ImGui::SliderScalar("horizon [s]", ImGuiDataType_Double, &horizon, &hlo, &hhi, "%.2f")) {
    // A whole number of steps, as the scenario requires.
    next.horizon_s = std::max(1.0, std::round(horizon / next.dt)) * next.dt;
  }
  const double dts[] = {0.001, 0.002, 0.005, 0.01, 0.02};
  if (ImGui::BeginCombo("dt [s]", fmt("%g", next.dt).c_str())) {
    for (double dt : dts) {
      if (ImGui::Selectable(fmt("%g", dt).c_str(), dt == next.dt)) {
        next.horizon_s = std::max(1.0, std::round(next.horizon_s / dt)) * dt;
        next.dt = dt;
      }
    }
    ImGui::EndCombo();
  }
  ImGui::Text("slack");
  ImGui::SameLine();
  radio("hard", &next.slack, SlackLaw::kHard);
  ImGui::SameLine();
  radio("smooth", &next.slack, SlackLaw::kSmooth);
  ImGui::Text("back-end");
  ImGui::SameLine();
  if (radio("analytic", &next.backend, Backend::kAnalytic)) next.scheme = DiscreteScheme::kExplicitEuler;
  ImGui::SameLine();
  if (radio("mujoco", &next.backend, Backend::kMujoco)) next.scheme = DiscreteScheme::kMujocoEuler;
  if (next.backend == Backend::kAnalytic) {
    ImGui::SameLine();
    bool mujoco_scheme = next.scheme == DiscreteScheme::kMujocoEuler;
    if (ImGui::Checkbox("MuJoCo's Euler", &mujoco_scheme))
      next.scheme = mujoco_scheme ? DiscreteScheme::kMujocoEuler : DiscreteScheme::kExplicitEuler;
  }
}

void StudioPanel::cost_section(PanelState& state, Scenario& next) {
  if (!header(state, "cost", "Cost weights", true)) return;
  ImGui::TextColored(kDimColour, "terminal Wx (log scale; Ctrl+click to type)");
  for (int k = 0; k < kStateDim; ++k) {
    ImGui::PushID(k);
    weight_slider(("Wx " + std::string(kStateNames[k])).c_str(), &next.Wx[k], 1e4);
    ImGui::PopID();
  }
  ImGui::TextColored(kDimColour, "control Wu, order vv1 vv2 vm");
  for (int k = 0; k < kControlDim; ++k) {
    ImGui::PushID(10 + k);
    weight_slider(("Wu " + std::string(kControlNames[k])).c_str(), &next.Wu[k], 1e2);
    ImGui::PopID();
  }
}

void StudioPanel::plant_section(StudioSession& session, PanelState& state, Scenario& next) {
  if (!header(state, "plant", "Plant (Table I)", false)) return;
  PlannerOptions o = session.planner_options();
  if (ImGui::Checkbox("the planner knows the edits", &o.plan_with_plant)) session.set_planner_options(o);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("off: the simulated plant differs from the planner's model\n(a model mismatch, as `record` runs it)");
  PlantParameters shown = simulated_plant(base_, next.run);
  for (std::string_view name : parameter_names()) {
    const std::string key(name);
    ImGui::PushID(key.c_str());
    double* value = parameter_by_name(shown, name);
    double edited = *value;
    const bool overridden = *value != *parameter_by_name(base_, name) ||
                            std::any_of(next.run.plant.begin(), next.run.plant.end(),
                                        [&](const auto& e) { return e.first == key; });
    if (ImGui::InputDouble(key.c_str(), &edited, 0.0, 0.0, "%.6g", ImGuiInputTextFlags_EnterReturnsTrue)) {
      std::erase_if(next.run.plant, [&](const auto& e) { return e.first == key; });
      if (edited != *parameter_by_name(base_, name)) next.run.plant.emplace_back(key, edited);
    }
    if (overridden) {
      ImGui::SameLine();
      if (ImGui::SmallButton("reset")) std::erase_if(next.run.plant, [&](const auto& e) { return e.first == key; });
    }
    ImGui::PopID();
  }
}

void StudioPanel::disturbance_section(PanelState& state, Scenario& next) {
  if (!header(state, "disturbance", "Disturbance", false)) return;
  Disturbance& d = next.run.disturbance;
  radio("none", &d.kind, Disturbance::Kind::kNone);
  ImGui::SameLine();
  radio("impulse", &d.kind, Disturbance::Kind::kImpulse);
  ImGui::SameLine();
  radio("step", &d.kind, Disturbance::Kind::kStep);
  ImGui::InputDouble("at [s]", &d.time_s, 0.1, 0.5, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::InputDouble("torque [N m]", &d.torque, 0.5, 2.0, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue);
  if (d.kind == Disturbance::Kind::kImpulse)
    ImGui::InputDouble("length [s]", &d.duration_s, 0.01, 0.1, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue);
}

void StudioPanel::files_section(StudioSession& session, PanelState& state, PanelRequests& requests) {
  if (!header(state, "files", "Files", false)) return;
  ImGui::InputText("##settings", &state.settings_path);
  ImGui::SameLine();
  if (ImGui::Button("Save")) session.save_settings(state.settings_path);
  ImGui::SameLine();
  if (ImGui::Button("Load")) session.load_settings(state.settings_path);
  ImGui::InputText("##mjcf", &state.model_path);
  ImGui::SameLine();
  if (ImGui::Button("Open MJCF")) session.open_model(state.model_path);
  ImGui::TextColored(kDimColour, "or drop an .xml (model) or .json (settings) on the window");
  ImGui::InputText("##png", &state.screenshot_path);
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) requests.screenshot = state.screenshot_path;
  ImGui::InputText("##mp4", &state.video_path);
  ImGui::SameLine();
  if (!state.recording) {
    if (ImGui::Button("Record")) requests.record_start = state.video_path;
  } else if (ImGui::Button("Stop")) {
    requests.record_stop = true;
  }
}

void StudioPanel::view_section(PanelState& state) {
  if (!header(state, "view", "View and controls", false)) return;
  ImGui::Checkbox("ghosts", &state.view.ghosts);
  ImGui::SameLine();
  ImGui::Checkbox("foot trace", &state.view.trace);
  ImGui::SameLine();
  ImGui::Checkbox("overlay", &state.view.overlay);
  ImGui::SameLine();
  ImGui::Checkbox("plots", &state.show_plots);
  if (ImGui::Button("Reset camera")) state.reset_camera = true;
  ImGui::TextColored(kDimColour,
                     "left drag rotate, right drag pan, scroll zoom,\n"
                     "double-click select, Ctrl+left/right drag: push\n"
                     "(torque / force) the selected link;\n"
                     "space pause, backspace reset, right arrow step,\n"
                     "R re-plan, +/- speed, F12 screenshot");
}

}  // namespace has::studio
