#include "ankle/ilqg.h"

#include "engine/ilqg_solver.h"

namespace has {
namespace engine {
HAS_ENGINE_INSTANTIATE_ILQG(kStateDim, kControlDim);
}  // namespace engine

IlqgResult solve_ilqg(DynamicsModel& dynamics, const OptimalControlProblem& problem,
                      const std::vector<Control>& initial_controls, const IlqgOptions& options,
                      IlqgWorkspace* workspace) {
  return engine::solve_ilqg(dynamics, problem.engine_problem(), initial_controls, options, workspace);
}

IlqgResult solve_fddp(DynamicsModel& dynamics, const OptimalControlProblem& problem,
                      const std::vector<State>& initial_states,
                      const std::vector<Control>& initial_controls, const IlqgOptions& options) {
  return engine::solve_fddp(dynamics, problem.engine_problem(), initial_states, initial_controls, options);
}

std::vector<State> rollout(DynamicsModel& dynamics, const State& x0, const std::vector<Control>& controls) {
  return engine::rollout<kStateDim, kControlDim>(dynamics, x0, controls);
}

}  // namespace has
