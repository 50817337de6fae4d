#include "sim/run_mode.h"

namespace has {

std::string_view to_string(RunMode mode) {
  switch (mode) {
    case RunMode::kOpenLoop: return "open_loop";
    case RunMode::kFeedback: return "feedback";
    case RunMode::kMpc: return "mpc";
  }
  return "feedback";
}

std::optional<RunMode> run_mode_from_string(std::string_view name) {
  if (name == "open_loop") return RunMode::kOpenLoop;
  if (name == "feedback") return RunMode::kFeedback;
  if (name == "mpc") return RunMode::kMpc;
  return std::nullopt;
}

}  // namespace has
