// The session as JSON, for the script's `status FILE` (tests read it) and for bug
// reports: the settings (the scenario schema), the model, the error and message shown
// in the panel, the planner's state, the adopted plan (cost, iterations, termination,
// solve time, Table III totals Um and Ua), the run (mode, time, state, MPC statistics)
// and the comparison of the three actuator sets.
#pragma once

#include <nlohmann/json.hpp>

#include "app/studio/session.h"

namespace has::studio {

nlohmann::json session_status(const StudioSession& session);

}  // namespace has::studio
