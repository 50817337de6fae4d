#include "app/studio/ui_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/session.h"

namespace has::studio {

std::string count_text(long n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string termination_text(IlqgTermination t) { return std::string(to_string(t)); }

std::string best_start_text(const std::string& best, std::size_t starts, double total_ms) {
  if (starts <= 1) return "start: " + best;
  char text[64];
  std::snprintf(text, sizeof text, " (%.0f ms): ", total_ms);
  return "best of " + count_text(static_cast<long>(starts), "start") + text + best;
}

std::string run_mode_label(RunMode mode) {
  switch (mode) {
    case RunMode::kOpenLoop: return "open loop";
    case RunMode::kFeedback: return "feedback policy";
    case RunMode::kMpc: return "MPC";
  }
  return "?";
}

std::string mpc_text(const StudioSession& session) {
  const LiveSimulation& sim = session.sim();
  if (!sim.started() || sim.setup().mode != RunMode::kMpc) return "MPC: off";
  const MpcStats& m = sim.mpc_stats();
  const int age = sim.step_index() - sim.active_offset();
  char text[160];
  std::snprintf(text, sizeof text, "MPC: %s, solve %.2f ms mean, %.2f max; plan %s old",
                count_text(m.replans, "re-plan").c_str(), m.mean_solve_ms, m.max_solve_ms,
                count_text(age, "step").c_str());
  return text;
}

double rounded_horizon(double horizon_s, double dt) {
  return std::max(1.0, std::round(horizon_s / dt)) * dt;
}

std::string horizon_rounding_text(double typed, double rounded, double dt) {
  char text[160];
  std::snprintf(text, sizeof text, "horizon %.6g s rounded to %.6g s (%s of %g s)", typed, rounded,
                count_text(std::lround(rounded / dt), "step").c_str(), dt);
  return text;
}

}  // namespace has::studio
