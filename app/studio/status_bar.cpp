#include "app/studio/status_bar.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "app/studio/fixed_window.h"
#include "app/studio/ui_text.h"

namespace has::studio {
namespace {

const ImVec4 kErrorColour(1.0f, 0.42f, 0.38f, 1.0f);
const ImVec4 kDimColour(0.65f, 0.68f, 0.72f, 1.0f);
// Recording is a state, not a fault: amber, never the error's red.
const ImVec4 kRecordingColour(1.0f, 0.76f, 0.30f, 1.0f);

std::string fmt_cost(double cost) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", cost);
  return text;
}

std::string planner_text(const StudioSession& session) {
  // The solve in progress: elapsed time, the start whose iteration came last, and the
  // best plan found so far (the anytime plan shown while the search goes on).
  if (session.plan_pending()) {
    const PlannerProgress p = session.planner_progress();
    if (!p.busy) return "planner: planning...";
    char text[160];
    const auto plan = session.plan();
    const bool anytime = plan && plan->request_id == p.request_id && !plan->final;
    std::snprintf(text, sizeof text, "planner: planning %.1f s, %s iteration %d cost %.4g%s", p.elapsed_ms / 1000.0,
                  p.start.empty() ? "first start" : p.start.c_str(), p.iteration, p.cost,
                  anytime ? (", best so far " + fmt_cost(plan->result.best.cost)).c_str() : "");
    return text;
  }
  if (session.plan_stale()) return "planner: settings changed, press R to re-plan";
  return "planner: ready";
}

std::string run_text(const StudioSession& session) {
  const LiveSimulation& sim = session.sim();
  char text[96];
  if (!sim.started()) return "run: waiting for the first plan";
  std::snprintf(text, sizeof text, "t = %.2f s   %s at %.3gx   ", sim.time(), session.paused ? "PAUSED" : "running",
                session.speed);
  return text + run_mode_label(sim.setup().mode) + "   " + mpc_text(session);
}

}  // namespace

void draw_status_bar(StudioSession& session, PanelState& state, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  const ImGuiWindowFlags flags = kFixedWindowFlags | ImGuiWindowFlags_NoTitleBar |
                                 ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse;
  if (!ImGui::Begin("##status", nullptr, flags)) {
    ImGui::End();
    return;
  }
  const float right = ImGui::GetWindowContentRegionMax().x;
  ImGui::TextUnformatted(planner_text(session).c_str());
  const std::string rate = state.offscreen ? "offscreen" : [&] {
    char text[32];
    std::snprintf(text, sizeof text, "%5.1f fps", state.fps);
    return std::string(text);
  }();
  ImGui::SameLine(right - ImGui::CalcTextSize(rate.c_str()).x);
  ImGui::TextColored(kDimColour, "%s", rate.c_str());

  ImGui::TextUnformatted(run_text(session).c_str());
  if (!state.recording_text.empty()) {
    const std::string rec = "REC  " + state.recording_text;
    ImGui::SameLine(std::max(ImGui::GetCursorPosX(), right - ImGui::CalcTextSize(rec.c_str()).x));
    ImGui::TextColored(kRecordingColour, "%s", rec.c_str());
  }

  // The message or the error: two lines, wrapped; a longer text scrolls in its box.
  const bool error = !session.error().empty();
  const float dismiss_w = error ? ImGui::CalcTextSize("dismiss").x + 2.0f * ImGui::GetStyle().FramePadding.x + 8.0f : 0.0f;
  const ImVec2 box(ImGui::GetContentRegionAvail().x - dismiss_w, ImGui::GetContentRegionAvail().y);
  ImGui::BeginChild("##message", box, false);
  ImGui::PushTextWrapPos(0.0f);
  if (error) ImGui::TextColored(kErrorColour, "%s", session.error().c_str());
  else ImGui::TextColored(kDimColour, "%s", session.message().c_str());
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
  if (error) {
    ImGui::SameLine();
    if (ImGui::SmallButton("dismiss")) session.clear_error();
  }
  ImGui::End();
}

}  // namespace has::studio
