// How a plan drives the simulated plant.
#pragma once

#include <optional>
#include <string_view>

namespace has {

enum class RunMode {
  kOpenLoop,  // u_k as planned
  kFeedback,  // the ILQG policy u_k + L_k (x - x_k), clamped to the box
  kMpc,       // receding horizon: re-plan from the simulated state, warm-started
};

std::string_view to_string(RunMode mode);  // "open_loop", "feedback", "mpc"
std::optional<RunMode> run_mode_from_string(std::string_view name);

}  // namespace has
