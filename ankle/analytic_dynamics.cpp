#include "ankle/analytic_dynamics.h"

#include <stdexcept>

namespace has {

AnalyticDynamics::AnalyticDynamics(const PlantParameters& params, DiscreteScheme scheme, double dt)
    : params_(params), scheme_(scheme), dt_(dt) {
  const std::string problem = check_plant_parameters(params);
  if (!problem.empty()) throw std::invalid_argument(problem);
  if (!(dt > 0.0)) throw std::invalid_argument("dt must be positive");
}

State AnalyticDynamics::step(const State& x, const Control& u) {
  return discrete_step(params_, scheme_, dt_, x, u);
}

void AnalyticDynamics::linearize(const State& x, const Control& u, StateMatrix* A,
                                 ControlMatrix* B) {
  discrete_step(params_, scheme_, dt_, x, u, A, B);
}

void AnalyticDynamics::set_slack(SlackLaw law, double width) {
  params_.slack = law;
  params_.slack_width = width;
}

std::unique_ptr<DynamicsModel> AnalyticDynamics::clone_model() const {
  return std::make_unique<AnalyticDynamics>(*this);
}

}  // namespace has
