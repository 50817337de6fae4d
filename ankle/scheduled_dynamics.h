// The ankle held in one mode per knot: which strings are taut at each knot is given
// (a TautSchedule), not read from the margins. Each knot's step is the reference model
// under SlackLaw::kGiven with that knot's flags (eq. 2's h_k as constants), so the
// dynamics are smooth in (x, u) and ILQG sees the true force of a taut string at the
// edge of tautness, where the hard law's derivative is zero and the smooth law's force
// is half. A plan under it is a plan under the hard law wherever each state lies on
// its mode's side of the switch (ankle/schedule_polish.h keeps it there).
//
// The engine's knot-indexed step_at / linearize_at carry the knot; step() and
// linearize() without a knot evaluate the hard law (the law the schedule stands for).
#pragma once

#include <array>
#include <vector>

#include "ankle/dynamics_model.h"
#include "model/reference_dynamics.h"
#include "model/string_margins.h"

namespace has {

// taut[k][m]: the string of muscle m (0 or 1) is taut at knot k (horizon entries).
using TautSchedule = std::vector<std::array<bool, 2>>;

// The hard law's flags along `states` (N + 1 states; N entries, one per step).
TautSchedule hard_schedule(const PlantParameters& p, const std::vector<State>& states);

class ScheduledDynamics final : public DynamicsModel {
 public:
  // `params`' own slack law is ignored: knots follow `schedule`, step() the hard law.
  ScheduledDynamics(const PlantParameters& params, DiscreteScheme scheme, double dt, TautSchedule schedule);

  State step_at(int k, const State& x, const Control& u) override;
  void linearize_at(int k, const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) override;
  State step(const State& x, const Control& u) override;
  void linearize(const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) override;
  double dt() const override { return dt_; }
  // The schedule replaces any law: a continuation has nothing to change here.
  void set_slack(SlackLaw, double) override {}
  std::unique_ptr<DynamicsModel> clone_model() const override;

  const TautSchedule& schedule() const { return schedule_; }

 private:
  const PlantParameters& knot_parameters(int k);

  PlantParameters hard_;   // the hard law
  PlantParameters given_;  // SlackLaw::kGiven, flags set per knot
  DiscreteScheme scheme_;
  double dt_;
  TautSchedule schedule_;
};

}  // namespace has
