// The engine's ILQG and FDDP (engine/ilqg.h) for the ankle: its dimensions, its
// problem (actuator mask, eq. 19's cost with an optional tracking term) and its
// dynamics back-ends. Instantiated once, in ankle/ilqg.cpp.
#pragma once

#include <vector>

#include "ankle/dynamics_model.h"
#include "ankle/problem.h"
#include "ankle/trajectory.h"
#include "engine/ilqg.h"

namespace has {

using engine::AcceptedStep;
using engine::IlqgOptions;
using engine::IlqgTermination;
using engine::IlqgTiming;
using engine::is_converged;
using engine::to_string;
using IlqgResult = engine::IlqgResult<kStateDim, kControlDim>;
using IlqgWorkspace = engine::IlqgWorkspace<kStateDim, kControlDim>;

// Solves from the given initial control sequence (horizon entries; projected into the
// problem's effective box first). The dynamics model is used, not copied; a workspace
// kept across solves (MPC) spares the solver its allocations (engine/ilqg.h).
IlqgResult solve_ilqg(DynamicsModel& dynamics, const OptimalControlProblem& problem,
                      const std::vector<Control>& initial_controls, const IlqgOptions& options = {},
                      IlqgWorkspace* workspace = nullptr);

// Feasibility-driven DDP from a state guess (engine/ilqg.h, solve_fddp).
IlqgResult solve_fddp(DynamicsModel& dynamics, const OptimalControlProblem& problem,
                      const std::vector<State>& initial_states,
                      const std::vector<Control>& initial_controls, const IlqgOptions& options = {});

// Rolls a control sequence out from x0 (no feedback); returns N + 1 states.
std::vector<State> rollout(DynamicsModel& dynamics, const State& x0, const std::vector<Control>& controls);

}  // namespace has
