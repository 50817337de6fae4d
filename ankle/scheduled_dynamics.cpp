#include "ankle/scheduled_dynamics.h"

#include <stdexcept>
#include <string>


namespace has {

TautSchedule hard_schedule(const PlantParameters& p, const std::vector<State>& states) {
  TautSchedule schedule(states.empty() ? 0 : states.size() - 1);
  for (std::size_t k = 0; k < schedule.size(); ++k) {
    const std::array<double, 2> margins = string_margins(p, states[k]);
    for (int m = 0; m < 2; ++m) schedule[k][m] = margins[m] >= 0.0;
  }
  return schedule;
}

ScheduledDynamics::ScheduledDynamics(const PlantParameters& params, DiscreteScheme scheme, double dt,
                                     TautSchedule schedule)
    : hard_(params), given_(params), scheme_(scheme), dt_(dt), schedule_(std::move(schedule)) {
  hard_.slack = SlackLaw::kHard;
  given_.slack = SlackLaw::kGiven;
  const std::string problem = check_plant_parameters(hard_);
  if (!problem.empty()) throw std::invalid_argument(problem);
  if (!(dt > 0.0)) throw std::invalid_argument("dt must be positive");
}

const PlantParameters& ScheduledDynamics::knot_parameters(int k) {
  if (k < 0 || k >= static_cast<int>(schedule_.size())) {
    throw std::out_of_range("ScheduledDynamics: knot " + std::to_string(k) + " is past the schedule's " +
                            std::to_string(schedule_.size()) + " knots");
  }
  for (int m = 0; m < 2; ++m) given_.given_flags[m] = schedule_[static_cast<std::size_t>(k)][m] ? 1.0 : 0.0;
  return given_;
}

State ScheduledDynamics::step_at(int k, const State& x, const Control& u) {
  return discrete_step(knot_parameters(k), scheme_, dt_, x, u);
}

void ScheduledDynamics::linearize_at(int k, const State& x, const Control& u, StateMatrix* A,
                                     ControlMatrix* B) {
  discrete_step(knot_parameters(k), scheme_, dt_, x, u, A, B);
}

State ScheduledDynamics::step(const State& x, const Control& u) {
  return discrete_step(hard_, scheme_, dt_, x, u);
}

void ScheduledDynamics::linearize(const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) {
  discrete_step(hard_, scheme_, dt_, x, u, A, B);
}

std::unique_ptr<DynamicsModel> ScheduledDynamics::clone_model() const {
  return std::make_unique<ScheduledDynamics>(*this);
}

}  // namespace has
