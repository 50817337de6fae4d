#include "app/studio/plan_request.h"

#include "app/planning.h"

namespace has::studio {
namespace {

// The settings with everything the planner does not read set to its default.
Scenario plan_part(const Scenario& s, const PlannerOptions& options) {
  Scenario p = s;
  p.name.clear();
  p.run = RunSettings{};
  if (options.plan_with_plant) p.run.plant = s.run.plant;
  return p;
}

}  // namespace

ModelPtr planner_model(const mjModel* model, const Scenario& settings, const PlannerOptions& options) {
  ModelPtr copy(mj_copyModel(nullptr, model));
  if (options.plan_with_plant && !settings.run.plant.empty())
    write_plant_parameters(simulated_plant(read_plant_parameters(copy.get()), settings.run), copy.get());
  return copy;
}

PlanRequest make_plan_request(const Scenario& settings, const mjModel* planner_model,
                              const PlannerOptions& options) {
  PlanRequest request;
  request.problem = make_problem(settings, planner_model);
  request.dynamics = make_dynamics(settings, planner_model);
  const PlantParameters p = planning_parameters(settings, planner_model);
  request.slack = p.slack;
  request.slack_width = p.slack_width;
  request.escape.enabled = options.escape;
  request.escape.ilqg.max_iterations = options.max_iterations;
  return request;
}

bool same_plan_settings(const Scenario& a, const Scenario& b, const PlannerOptions& options) {
  return same_scenario(plan_part(a, options), plan_part(b, options));
}

}  // namespace has::studio
