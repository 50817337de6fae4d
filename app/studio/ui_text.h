// The sentences the panel and the status bar show, as plain functions (tested without a
// window): counts with their grammar, the planner's readouts in words, the run mode as
// the user reads it (never the scenario file's internal names), the horizon's rounding.
#pragma once

#include <cstddef>
#include <string>

#include "ankle/ilqg.h"
#include "scenario/run_settings.h"

namespace has::studio {

class StudioSession;

// "1 start", "4 starts", "0 starts".
std::string count_text(long n, const std::string& noun);
// Why ILQG stopped, in full.
std::string termination_text(IlqgTermination t);
// "start: zero" for one start, "best of 4 starts (40 ms): zero" for several.
std::string best_start_text(const std::string& best, std::size_t starts, double total_ms);
// "open loop", "feedback policy", "MPC".
std::string run_mode_label(RunMode mode);
// The MPC readout: re-plans, solve times and the age of the plan being applied (control
// steps since the step it was requested for); "MPC: off" in the other modes.
std::string mpc_text(const StudioSession& session);

// A horizon made a whole number (at least one) of steps of dt.
double rounded_horizon(double horizon_s, double dt);
// "horizon 1.234 s rounded to 1.23 s (123 steps of 0.01 s)".
std::string horizon_rounding_text(double typed, double rounded, double dt);

}  // namespace has::studio
