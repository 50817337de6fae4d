#include "app/studio/panel.h"

#include <imgui_stdlib.h>

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/studio/fixed_window.h"
#include "app/studio/numbered_path.h"
#include "app/studio/parameter_help.h"
#include "app/studio/ui_text.h"
#include "ankle/trajectory.h"

namespace has::studio {
namespace {

const char* const kStateNames[kStateDim] = {"theta", "omega", "P1", "P2", "i"};
const char* const kControlNames[kControlDim] = {"vv1", "vv2", "vm"};
const ImVec4 kDimColour(0.65f, 0.68f, 0.72f, 1.0f);

std::string fmt(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// Remembers where the last item was drawn, under `name`.
void note(PanelState& state, const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  state.layout[name] = {a.x, a.y, b.x, b.y};
}

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// One line that never runs past the panel: cut with "..." where it would, the whole
// text as the tooltip (a wrapped line would move every control below it).
void fitted_text(const std::string& text) {
  const float room = ImGui::GetContentRegionAvail().x;
  if (ImGui::CalcTextSize(text.c_str()).x <= room) {
    ImGui::TextUnformatted(text.c_str());
    return;
  }
  std::string cut = text;
  while (!cut.empty() && ImGui::CalcTextSize((cut + "...").c_str()).x > room) cut.pop_back();
  ImGui::TextUnformatted((cut + "...").c_str());
  tooltip(text.c_str());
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

std::optional<double> parse_number(const std::string& text) {
  const auto begin = text.find_first_not_of(' '), end = text.find_last_not_of(' ');
  if (begin == std::string::npos) return std::nullopt;
  double v = 0.0;
  const char* first = text.data() + begin;
  const char* last = text.data() + end + 1;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return v;
}

}  // namespace

void remember_file(PanelState& state, const std::string& path, bool session) {
  const std::string full = absolute_path(path);
  std::erase_if(state.recent, [&](const RecentFile& f) { return f.path == full; });
  state.recent.insert(state.recent.begin(), RecentFile{full, session});
  if (state.recent.size() > 8) state.recent.resize(8);
}

PanelRequests StudioPanel::draw(StudioSession& session, PanelState& state, ImVec2 pos, ImVec2 size) {
  PanelRequests requests;
  if (base_generation_ != session.model_generation()) {
    base_ = read_plant_parameters(session.model());
    base_generation_ = session.model_generation();
  }
  state.layout.clear();
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  const ImGuiWindowFlags flags = kFixedWindowFlags | ImGuiWindowFlags_NoTitleBar;
  if (!ImGui::Begin("Hybrid Actuator Studio", nullptr, flags)) {
    ImGui::End();
    return requests;
  }
  const ImVec2 window_min = ImGui::GetWindowPos();
  state.layout["panel"] = {window_min.x, window_min.y, window_min.x + ImGui::GetWindowWidth(),
                           window_min.y + ImGui::GetWindowHeight()};
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  plan_section(session, state);
  run_section(session, state);  // applies its own edits
  Scenario next = session.settings();
  cost_section(state, next);  // above Task: in view at 1280x800 (issue 10)
  task_section(session, state, next);
  plant_section(session, state, next);
  disturbance_section(session, state, next);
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
  const bool open = ImGui::CollapsingHeader(label, default_open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
  note(state, std::string("section ") + name);
  return open;
}

bool StudioPanel::number_field(StudioSession& session, PanelState& state, const std::string& label,
                               double* value, const char* format) {
  // The layout's name: the visible label, or for a field without one ("##Wx_run
  // theta") what follows the ##.
  const auto hashes = label.find("##");
  const std::string name = hashes == 0 ? label.substr(2) : label.substr(0, hashes);
  std::string& draft = drafts_.try_emplace(label, fmt(format, *value)).first->second;
  ImGui::InputText(label.c_str(), &draft, ImGuiInputTextFlags_CharsScientific);
  note(state, name);
  bool applied = false;
  // Enter and a click elsewhere both end the edit (Esc has restored the text by then):
  // the typed value applies then, not at every keystroke, and is never dropped.
  if (ImGui::IsItemDeactivated()) {
    const std::optional<double> typed = parse_number(draft);
    if (!typed || !std::isfinite(*typed)) {
      session.set_error("\"" + draft + "\" is not a number: " + name + " stays " + fmt(format, *value));
    } else if (*typed != *value) {
      *value = *typed;
      applied = true;
    }
  }
  // Outside an edit the field shows the value (which may change by other means).
  if (!ImGui::IsItemActive()) draft = fmt(format, *value);
  return applied;
}

void StudioPanel::plan_section(StudioSession& session, PanelState& state) {
  if (!header(state, "plan", "Plan", true)) return;
  if (ImGui::Button("Re-plan (R)")) session.replan();
  note(state, "Re-plan");
  PlannerOptions o = session.planner_options();
  bool changed = false;
  ImGui::SameLine();
  changed |= ImGui::Checkbox("auto", &o.auto_replan);
  tooltip("re-plan whenever a setting the planner reads changes");
  ImGui::SameLine();
  changed |= ImGui::Checkbox("escape optima", &o.escape);
  tooltip("on: continuation of the slack flag and several starts, the cheapest kept;\n"
          "off: one ILQG solve from zero controls");
  changed |= ImGui::SliderInt("ILQG iterations", &o.max_iterations, 1, 1000, "%d", ImGuiSliderFlags_Logarithmic);
  if (changed) session.set_planner_options(o);

  // Always the same lines, so nothing below moves when the first plan arrives.
  const auto plan = session.plan();
  if (plan) {
    const IlqgResult& best = plan->result.best;
    const ControlTotals totals = control_totals(best.plan.controls);
    ImGui::Text("plan #%llu  %s  cost %.4g", static_cast<unsigned long long>(plan->request_id),
                std::string(to_string(plan->request.problem.actuators)).c_str(), best.cost);
    ImGui::Text("%s in %.1f ms", count_text(best.iterations, "ILQG iteration").c_str(), best.solve_ms);
    if (ImGui::IsItemHovered()) {
      // MJPC's timing breakdown of the winning start's last stage.
      const IlqgTiming& t = best.timing;
      ImGui::SetTooltip("rollout %.2f ms, derivatives %.2f ms,\nbackward pass %.2f ms, line search %.2f ms",
                        t.rollout_ms, t.derivatives_ms, t.backward_ms, t.line_search_ms);
    }
    ImGui::TextUnformatted(termination_text(best.termination).c_str());
    note(state, "termination");
    fitted_text(best_start_text(plan->result.best_start, plan->result.starts.size(), plan->result.total_ms));
    note(state, "best start");
    ImGui::Text("Table III:  Um = %.1f   Ua = %.1f", totals.Um, totals.Ua);
  } else {
    for (const char* line : {"no plan yet", "", "", "", ""}) ImGui::TextColored(kDimColour, "%s", line);
  }
  // The solve in progress: log10 of the cost of every accepted iteration (all starts in
  // order) and Cancel, which keeps the best plan so far. Always drawn, so nothing moves.
  {
    const PlannerProgress p = session.planner_progress();
    std::vector<float> history;
    for (double c : p.cost_history) history.push_back(static_cast<float>(std::log10(std::max(c, 1e-300))));
    const std::string label = p.busy ? "log10 cost per iteration (" + std::to_string(history.size()) + ")" : "planner idle";
    ImGui::PlotLines("##cost_history", history.empty() ? nullptr : history.data(), static_cast<int>(history.size()),
                     0, label.c_str(), FLT_MAX, FLT_MAX, ImVec2(ImGui::GetContentRegionAvail().x * 0.75f, 40.0f));
    ImGui::SameLine();
    ImGui::BeginDisabled(!p.busy);
    if (ImGui::Button("Cancel")) session.cancel_plan();
    ImGui::EndDisabled();
    note(state, "Cancel");
  }
  bool overlay = session.overlay_sets;
  if (ImGui::Checkbox("overlay the three actuator sets", &overlay)) session.set_overlay_sets(overlay);
  note(state, "Overlay");
  tooltip("motor, pneumatic and hybrid plans for this start, solved in the\n"
          "background and drawn dashed in the phase plane; while on they are\n"
          "planned again after every change of the task");
  const Comparison& c = session.comparison();
  if (ImGui::BeginTable("comparison", 4, ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("set");
    ImGui::TableSetupColumn("cost");
    ImGui::TableSetupColumn("Um");
    ImGui::TableSetupColumn("Ua");
    ImGui::TableHeadersRow();
    for (int i = 0; i < 3; ++i) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(std::string(to_string(Comparison::kSets[i])).c_str());
      const auto p = c.plan(i);
      const char* empty = c.requested() ? "planning..." : "-";
      ImGui::TableNextColumn();
      if (!p) {
        ImGui::TextColored(kDimColour, "%s", empty);
        ImGui::TableNextColumn();
        ImGui::TableNextColumn();
        continue;
      }
      const ControlTotals t = control_totals(p->result.best.plan.controls);
      ImGui::Text("%.3g", p->result.best.cost);
      ImGui::TableNextColumn();
      ImGui::Text("%.1f", t.Um);
      ImGui::TableNextColumn();
      ImGui::Text("%.1f", t.Ua);
    }
    ImGui::EndTable();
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
  ImGui::SameLine();
  ImGui::SetNextItemWidth(std::max(40.0f, ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("steps").x -
                                              ImGui::GetStyle().ItemInnerSpacing.x));
  // Always there (it takes no line of its own): greyed out unless the mode is MPC.
  ImGui::BeginDisabled(mode != RunMode::kMpc);
  ImGui::SliderInt("steps##every", &next.run.replan_every, 1, 50);
  ImGui::EndDisabled();
  note(state, "MPC steps");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("MPC re-plans every this many control steps");
  // One size for Pause and Resume, so that the buttons after it stay where they were.
  const float pause_w = ImGui::CalcTextSize("Resume").x + 2.0f * ImGui::GetStyle().FramePadding.x;
  if (ImGui::Button(session.paused ? "Resume###pause" : "Pause###pause", ImVec2(pause_w, 0)))
    session.paused = !session.paused;
  note(state, "Pause");
  tooltip("space");
  ImGui::SameLine();
  if (ImGui::Button("Reset")) session.reset();
  note(state, "Reset");
  tooltip("Backspace: the trial from x0 again");
  ImGui::SameLine();
  if (ImGui::Button("Step")) session.step_once();
  note(state, "Step");
  tooltip("right arrow: one control step (while paused)");
  ImGui::SameLine();
  ImGui::Checkbox("loop", &session.loop);
  note(state, "loop");
  const double lo = kMinSpeed, hi = kMaxSpeed;
  ImGui::SliderScalar("speed (+/-)", ImGuiDataType_Double, &session.speed, &lo, &hi, "%.3gx",
                      ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  note(state, "speed");
  const double dlo = 0.1, dhi = 30.0;
  ImGui::SliderScalar("trial length [s]", ImGuiDataType_Double, &next.run.duration_s, &dlo, &dhi, "%.2f",
                      ImGuiSliderFlags_Logarithmic);
  const LiveSimulation& sim = session.sim();
  if (sim.started()) {
    const State x = sim.state();
    ImGui::Text("theta %.3f rad   omega %.3f rad/s", x[kTheta], x[kOmega]);
  } else {
    ImGui::TextColored(kDimColour, "theta -   omega -   (no plan yet)");
  }
  note(state, "state");
  ImGui::TextColored(kDimColour, "%s", state.selected.empty() ? "double-click the link, Ctrl+drag to push it"
                                                             : ("selected: " + state.selected + " (Ctrl+drag to push, Esc to clear)").c_str());
  if (!same_scenario(next, session.settings())) session.apply(next);
}

void StudioPanel::task_section(StudioSession& session, PanelState& state, Scenario& next) {
  if (!header(state, "task", "Task", true)) return;
  ImGui::Text("actuators");
  ImGui::SameLine();
  radio("motor", &next.actuators, ActuatorSet::kMotorOnly);
  ImGui::SameLine();
  radio("pneumatic", &next.actuators, ActuatorSet::kPneumaticOnly);
  ImGui::SameLine();
  radio("hybrid", &next.actuators, ActuatorSet::kHybrid);
  note(state, "hybrid");
  tracking_rows(session, state, next);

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

  // A whole number of steps, as the scenario requires: the label says how many, and a
  // typed value that is not a multiple of dt is rounded with a message saying so.
  const int steps = static_cast<int>(std::lround(next.horizon_s / next.dt));
  const std::string label = "horizon [s], " + count_text(steps, "step") + "###horizon";
  const double hlo = next.dt, hhi = 5.0;
  double horizon = next.horizon_s;
  const float label_w = ImGui::CalcTextSize(label.substr(0, label.find("###")).c_str()).x;
  ImGui::SetNextItemWidth(std::min(ImGui::CalcItemWidth(), ImGui::GetContentRegionAvail().x - label_w -
                                                               ImGui::GetStyle().ItemInnerSpacing.x));
  if (ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &horizon, &hlo, &hhi, "%.3f")) {
    const double rounded = rounded_horizon(horizon, next.dt);
    if (std::abs(rounded - horizon) > 1e-9 * std::max(1.0, horizon) && ImGui::GetIO().WantTextInput)
      session.set_message(horizon_rounding_text(horizon, rounded, next.dt));
    next.horizon_s = rounded;
  }
  note(state, "horizon");
  const double dts[] = {0.001, 0.002, 0.005, 0.01, 0.02};
  if (ImGui::BeginCombo("dt [s]", fmt("%g", next.dt).c_str())) {
    for (double dt : dts) {
      if (ImGui::Selectable(fmt("%g", dt).c_str(), dt == next.dt)) {
        next.horizon_s = rounded_horizon(next.horizon_s, dt);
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
  bool mujoco_scheme = next.scheme == DiscreteScheme::kMujocoEuler;
  ImGui::BeginDisabled(next.backend != Backend::kAnalytic);
  if (ImGui::Checkbox("analytic with MuJoCo's Euler scheme", &mujoco_scheme))
    next.scheme = mujoco_scheme ? DiscreteScheme::kMujocoEuler : DiscreteScheme::kExplicitEuler;
  ImGui::EndDisabled();
  note(state, "MuJoCo's Euler");
}

namespace {

// The first choice of a tracking task: a 1 Hz sine of 0.2 rad about the target's angle
// (slow and small enough for the hybrid: tests/sim follows it), a chirp over the same
// amplitude from 0.5 to 2 Hz, and the gait task's running weight
// (assets/scenarios/gait_tracking.json).
std::array<Reference, 4> default_references(const Scenario& s) {
  std::array<Reference, 4> r;
  r[static_cast<int>(ReferenceKind::kSine)].kind = ReferenceKind::kSine;
  r[static_cast<int>(ReferenceKind::kSine)].amplitude = 0.2;
  r[static_cast<int>(ReferenceKind::kSine)].frequency_hz = 1.0;
  r[static_cast<int>(ReferenceKind::kSine)].offset = std::clamp(s.x_des[kTheta], -2.9, 2.9);
  r[static_cast<int>(ReferenceKind::kChirp)].kind = ReferenceKind::kChirp;
  r[static_cast<int>(ReferenceKind::kChirp)].amplitude = 0.2;
  r[static_cast<int>(ReferenceKind::kChirp)].f0_hz = 0.5;
  r[static_cast<int>(ReferenceKind::kChirp)].f1_hz = 2.0;
  r[static_cast<int>(ReferenceKind::kCsv)].kind = ReferenceKind::kCsv;
  return r;
}
const State kDefaultWxRun = (State() << 200.0, 0.5, 0.0, 0.0, 0.0).finished();

// The width of each of `n` fields on one line whose labels take `labels` pixels (none:
// fields without a visible label, which ImGui does not space from one).
float field_width(int n, float labels, bool labelled = true) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float gaps = (n - 1) * style.ItemSpacing.x + (labelled ? n * style.ItemInnerSpacing.x : 0.0f);
  return std::max(30.0f, (ImGui::GetContentRegionAvail().x - labels - gaps) / n);
}

}  // namespace

void StudioPanel::tracking_rows(StudioSession& session, PanelState& state, Scenario& next) {
  if (!references_seeded_) {
    reference_by_kind_ = default_references(next);
    references_seeded_ = true;
  }
  reference_by_kind_[static_cast<int>(next.reference.kind)] = next.reference;  // the settings' own (a file loaded) win
  const bool tracking = is_tracking(next);
  task_kind_row(state, next, tracking);
  ImGui::BeginDisabled(!tracking);
  reference_kind_row(session, state, next);
  reference_parameter_rows(session, state, next);
  reference_csv_field(session, state, next);
  running_weight_row(session, state, next);
  ImGui::EndDisabled();
}

// Point-to-point keeps the tracking task it leaves, to come back to.
void StudioPanel::task_kind_row(PanelState& state, Scenario& next, bool tracking) {
  Reference& r = next.reference;
  ImGui::Text("task");
  ImGui::SameLine();
  if (ImGui::RadioButton("point-to-point", !tracking) && tracking) {
    tracking_reference_ = r;
    tracking_weight_ = next.Wx_run;
    r = Reference{};
    next.Wx_run = State::Zero();
  }
  note(state, "point-to-point");
  tooltip("reach x_des at the horizon with the least energy (eq. 19 as printed)");
  ImGui::SameLine();
  if (ImGui::RadioButton("tracking", tracking) && !tracking) {
    const bool first = tracking_reference_.kind == ReferenceKind::kConstant && (tracking_weight_.array() == 0.0).all();
    r = first ? reference_by_kind_[static_cast<int>(ReferenceKind::kSine)] : tracking_reference_;
    next.Wx_run = first ? kDefaultWxRun : tracking_weight_;
  }
  note(state, "tracking");
  tooltip("follow a reference theta(t) on the way: a running cost\ndt (x - r)' Wx_run (x - r) at every knot");
}

// A kind brings back its own parameters; csv needs a file read (the path typed below).
void StudioPanel::reference_kind_row(StudioSession& session, PanelState& state, Scenario& next) {
  Reference& r = next.reference;
  ImGui::Text("reference");
  ImGui::SameLine();
  ReferenceKind kind = r.kind;
  const std::pair<const char*, ReferenceKind> kinds[] = {{"hold", ReferenceKind::kConstant},
                                                         {"sine", ReferenceKind::kSine},
                                                         {"chirp", ReferenceKind::kChirp},
                                                         {"csv", ReferenceKind::kCsv}};
  for (const auto& [label, option] : kinds) {
    if (option != ReferenceKind::kConstant) ImGui::SameLine();
    radio(label, &kind, option);
    note(state, std::string("reference ") + label);
    if (option == ReferenceKind::kConstant) tooltip("x_des at every knot, weighted by Wx_run");
  }
  if (kind != r.kind) {
    Reference chosen = reference_by_kind_[static_cast<int>(kind)];
    if (kind == ReferenceKind::kCsv && !chosen.samples) {
      // No CSV read yet: the path typed in the field below, if there is one.
      if (csv_draft_.empty()) {
        session.set_error("no reference CSV yet: type its path (columns t,theta[,omega]) in the csv field; "
                          "the reference stays " + std::string(to_string(r.kind)));
        return;
      }
      try {
        chosen.path = csv_draft_;
        chosen.samples = std::make_shared<const ReferenceSamples>(read_reference_samples(csv_draft_));
        r = chosen;
      } catch (const std::exception& e) {
        session.set_error(std::string("no reference CSV: ") + e.what() + "; the reference stays " +
                          std::string(to_string(r.kind)));
      }
    } else {
      r = chosen;
    }
  }
}

void StudioPanel::reference_parameter_rows(StudioSession& session, PanelState& state, Scenario& next) {
  Reference& r = next.reference;
  // The parameters of every kind, each field greyed out unless its kind is chosen. The
  // names stand before the fields, so that a field's centre (where a click lands) is in
  // its box.
  const bool sine = r.kind == ReferenceKind::kSine, chirp = r.kind == ReferenceKind::kChirp;
  Reference& sine_shown = sine ? r : reference_by_kind_[static_cast<int>(ReferenceKind::kSine)];
  Reference& chirp_shown = chirp ? r : reference_by_kind_[static_cast<int>(ReferenceKind::kChirp)];
  const ImGuiStyle& style = ImGui::GetStyle();
  struct Parameter {
    const char* name;
    double* value;
    bool enabled;
  };
  const Parameter rows[2][3] = {
      {{"amplitude [rad]", chirp ? &chirp_shown.amplitude : &sine_shown.amplitude, sine || chirp},
       {"offset [rad]", &sine_shown.offset, sine},
       {nullptr, nullptr, false}},
      {{"f [Hz]", &sine_shown.frequency_hz, sine}, {"f0 [Hz]", &chirp_shown.f0_hz, chirp}, {"f1 [Hz]", &chirp_shown.f1_hz, chirp}}};
  for (const auto& row : rows) {
    int n = 0;
    float labels = 0.0f;
    for (const Parameter& p : row) {
      if (!p.name) continue;
      ++n;
      labels += ImGui::CalcTextSize(p.name).x + style.ItemInnerSpacing.x;
    }
    const float w = field_width(n, labels, false);
    for (int i = 0; i < n; ++i) {
      const Parameter& p = row[i];
      if (i > 0) ImGui::SameLine();
      ImGui::BeginDisabled(!p.enabled);
      ImGui::TextUnformatted(p.name);
      ImGui::SameLine(0.0f, style.ItemInnerSpacing.x);
      ImGui::SetNextItemWidth(w);
      number_field(session, state, std::string("##") + p.name, p.value, "%.4g");
      ImGui::EndDisabled();
    }
  }
}

void StudioPanel::running_weight_row(StudioSession& session, PanelState& state, Scenario& next) {
  const ImGuiStyle& style = ImGui::GetStyle();
  ImGui::Text("Wx_run");
  tooltip("the running state weight's diagonal: theta omega P1 P2 i");
  const float w = field_width(kStateDim, ImGui::CalcTextSize("Wx_run").x + style.ItemSpacing.x, false);
  for (int k = 0; k < kStateDim; ++k) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(w);
    const std::string name = std::string("Wx_run ") + kStateNames[k];
    number_field(session, state, "##" + name, &next.Wx_run[k], "%.4g");
    tooltip((name + " (type a weight >= 0; Enter or a click elsewhere applies it)").c_str());
  }
}

// The reference CSV's path: read when the field loses focus or on Enter; a file that
// cannot be read is refused with its reason and the reference stays as it was.
void StudioPanel::reference_csv_field(StudioSession& session, PanelState& state, Scenario& next) {
  Reference& r = next.reference;
  ImGui::TextUnformatted("csv");
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  ImGui::InputText("##csv path", &csv_draft_);
  note(state, "csv path");
  tooltip("a CSV of t,theta[,omega] covering the horizon (assets/gait/ankle_gait.csv)");
  const bool edited = ImGui::IsItemDeactivated();
  if (!ImGui::IsItemActive() && !edited && r.kind == ReferenceKind::kCsv) csv_draft_ = r.path;
  if (!edited || csv_draft_.empty() || (r.kind == ReferenceKind::kCsv && csv_draft_ == r.path)) return;
  try {
    Reference csv;
    csv.kind = ReferenceKind::kCsv;
    csv.path = csv_draft_;
    csv.samples = std::make_shared<const ReferenceSamples>(read_reference_samples(csv_draft_));
    r = csv;
  } catch (const std::exception& e) {
    session.set_error(std::string("reference CSV not read: ") + e.what() + "; the reference stays " +
                      std::string(to_string(r.kind)));
  }
}

// One row of log sliders per weight vector, each named in its tooltip and the layout
// ("Wx theta"), so that with Plan and Run above them the weights are in view at
// 1280x800 without scrolling (issue 10).
namespace {
template <int N>
void weight_row(PanelState& state, const char* prefix, int id,
                Eigen::Matrix<double, N, 1>* weights, const char* const names[], double max) {
  const float w = (ImGui::GetContentRegionAvail().x - (N - 1) * ImGui::GetStyle().ItemSpacing.x) / N;
  for (int k = 0; k < N; ++k) {
    ImGui::PushID(id + k);
    if (k > 0) ImGui::SameLine();
    ImGui::SetNextItemWidth(w);
    weight_slider("##w", &(*weights)[k], max);
    const std::string name = std::string(prefix) + " " + names[k];
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (log scale, 0 to %g; Ctrl+click to type)", name.c_str(), max);
    note(state, name);
    ImGui::PopID();
  }
}
}  // namespace

void StudioPanel::cost_section(PanelState& state, Scenario& next) {
  if (!header(state, "cost", "Cost weights", true)) return;
  ImGui::TextColored(kDimColour, "terminal Wx: theta omega P1 P2 i (log)");
  weight_row(state, "Wx", 0, &next.Wx, kStateNames, 1e4);
  ImGui::TextColored(kDimColour, "control Wu: vv1 vv2 vm (Ctrl+click: type)");
  weight_row(state, "Wu", 10, &next.Wu, kControlNames, 1e2);
}

void StudioPanel::plant_section(StudioSession& session, PanelState& state, Scenario& next) {
  if (!header(state, "plant", "Plant (Table I)", false)) return;
  PlannerOptions o = session.planner_options();
  if (ImGui::Checkbox("the planner knows the edits", &o.plan_with_plant)) session.set_planner_options(o);
  tooltip("off: the simulated plant differs from the planner's model\n(a model mismatch, as `record` runs it)");
  ImGui::TextColored(kDimColour, "applied on Enter or when the field loses focus");
  note(state, "plant hint");
  PlantParameters shown = simulated_plant(base_, next.run);
  for (std::string_view name : parameter_names()) {
    const std::string key(name);
    ImGui::PushID(key.c_str());
    double* value = parameter_by_name(shown, name);
    double edited = *value;
    const bool overridden = *value != *parameter_by_name(base_, name) ||
                            std::any_of(next.run.plant.begin(), next.run.plant.end(),
                                        [&](const auto& e) { return e.first == key; });
    if (number_field(session, state, "plant " + key + "##field", &edited, "%.6g")) {
      std::erase_if(next.run.plant, [&](const auto& e) { return e.first == key; });
      if (edited != *parameter_by_name(base_, name)) next.run.plant.emplace_back(key, edited);
    }
    if (const ParameterHelp* help = parameter_help(name); help && ImGui::IsItemHovered())
      ImGui::SetTooltip("%s [%s]\n%s", key.c_str(), std::string(help->unit).c_str(),
                        std::string(help->description).c_str());
    if (overridden) {
      ImGui::SameLine();
      if (ImGui::SmallButton("reset")) std::erase_if(next.run.plant, [&](const auto& e) { return e.first == key; });
    }
    ImGui::PopID();
  }
}

void StudioPanel::disturbance_section(StudioSession& session, PanelState& state, Scenario& next) {
  if (!header(state, "disturbance", "Disturbance", false)) return;
  Disturbance& d = next.run.disturbance;
  radio("none", &d.kind, Disturbance::Kind::kNone);
  ImGui::SameLine();
  radio("impulse", &d.kind, Disturbance::Kind::kImpulse);
  ImGui::SameLine();
  radio("step", &d.kind, Disturbance::Kind::kStep);
  number_field(session, state, "at [s]", &d.time_s, "%.3f");
  number_field(session, state, "torque [N m]", &d.torque, "%.3f");
  ImGui::BeginDisabled(d.kind != Disturbance::Kind::kImpulse);
  number_field(session, state, "length [s]", &d.duration_s, "%.3f");
  ImGui::EndDisabled();
}

void StudioPanel::files_section(StudioSession& session, PanelState& state, PanelRequests& requests) {
  if (!header(state, "files", "Files", false)) return;
  const float button_w = ImGui::CalcTextSize("Screenshot").x + 2.0f * ImGui::GetStyle().FramePadding.x;
  ImGui::InputText("##settings", &state.settings_path);
  note(state, "settings path");
  tooltip("settings: a scenario file (plan, record and screenshot read it)");
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    if (session.save_settings(state.settings_path)) remember_file(state, state.settings_path, false);
  }
  note(state, "Save");
  ImGui::SameLine();
  if (ImGui::Button("Load")) {
    if (session.load_settings(state.settings_path)) remember_file(state, state.settings_path, false);
  }
  note(state, "Load");
  ImGui::InputText("##session", &state.session_path);
  note(state, "session path");
  tooltip("the whole session: the settings, planner options, speed,\nview, overlay and camera");
  ImGui::SameLine();
  if (ImGui::Button("Save##session")) requests.save_session = state.session_path;
  note(state, "Save session");
  ImGui::SameLine();
  if (ImGui::Button("Load##session")) requests.load_session = state.session_path;
  note(state, "Load session");
  ImGui::SameLine();
  ImGui::TextColored(kDimColour, "session");
  if (ImGui::BeginCombo("recent", state.recent.empty() ? "(none yet)" : state.recent.front().path.c_str())) {
    for (const RecentFile& f : state.recent) {
      // Into the field of its kind, to load (or save over) from there.
      if (ImGui::Selectable((std::string(f.session ? "session: " : "settings: ") + f.path).c_str()))
        (f.session ? state.session_path : state.settings_path) = f.path;
    }
    ImGui::EndCombo();
  }
  note(state, "recent");
  ImGui::InputText("##mjcf", &state.model_path);
  note(state, "model path");
  ImGui::SameLine();
  if (ImGui::Button("Open MJCF")) session.open_model(state.model_path);
  note(state, "Open MJCF");
  ImGui::TextColored(kDimColour, "or drop an .xml or .json file on the window");
  ImGui::InputText("##png", &state.screenshot_path);
  note(state, "screenshot path");
  tooltip("each screenshot is numbered: studio-0001.png, studio-0002.png, ...");
  ImGui::SameLine();
  if (ImGui::Button("Screenshot", ImVec2(button_w, 0))) requests.screenshot = next_numbered_path(state.screenshot_path);
  note(state, "Screenshot");
  ImGui::InputText("##mp4", &state.video_path);
  note(state, "video path");
  tooltip("each video is numbered: studio-0001.mp4, ...");
  ImGui::SameLine();
  // Record and Stop share one place and one size: the second click stops.
  if (ImGui::Button(state.recording ? "Stop###record" : "Record###record", ImVec2(button_w, 0))) {
    if (state.recording) requests.record_stop = true;
    else requests.record_start = next_numbered_path(state.video_path);
  }
  note(state, "Record");
  if (ImGui::Button("Export the trial as CSV")) session.export_trial_csv(next_numbered_path(state.csv_path));
  note(state, "Export CSV");
  tooltip("t, the state, the control applied, the torques and the disturbance\nof every step so far, as `record` writes them (studio-0001.csv, ...)");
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
  ImGui::SameLine();
  if (ImGui::Button("Keys and mouse (F1)")) state.show_help = !state.show_help;
  note(state, "help");
}

}  // namespace has::studio
