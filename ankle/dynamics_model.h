// The ankle as a plant of the engine: x+ = F(x, u) of the 5 states and 3 controls of
// paper eq. (8), and its Jacobians (eqs. 11 to 13). Two implementations:
// AnalyticDynamics (the Eigen reference, exact Jacobians) and MujocoDynamics (mj_step on
// the MJCF, mjd_transitionFD). Beyond the engine's Plant it has the ankle's one setting
// that planning changes: the slack law of the strings (the continuation's smooth flag).
#pragma once

#include <memory>
#include <optional>

#include "engine/plant.h"
#include "model/plant_parameters.h"
#include "model/plant_types.h"
#include "model/reference_dynamics.h"

namespace has {

// The reference model (model/reference_dynamics.h) of a back-end's discrete dynamics:
// what the hard law's mode-schedule polish needs (its rows are the plant's string
// margins, its steps the reference under one mode per knot).
struct ReferencePlant {
  PlantParameters parameters;
  DiscreteScheme scheme = DiscreteScheme::kExplicitEuler;
  double dt = 0.0;
};

class DynamicsModel : public engine::Plant<kStateDim, kControlDim> {
 public:
  // The slack law the model evaluates; the continuation changes it.
  virtual void set_slack(SlackLaw law, double width) = 0;

  // An independent copy (own scratch memory), for another thread or a multi-start.
  virtual std::unique_ptr<DynamicsModel> clone_model() const = 0;

  // The same discrete dynamics as the reference model, where the back-end has one
  // (the analytic model is it; MuJoCo's Euler step is kMujocoEuler on the MJCF's
  // parameters). None: plan_best does not polish over mode schedules.
  virtual std::optional<ReferencePlant> reference_plant() const { return std::nullopt; }

  std::unique_ptr<engine::Plant<kStateDim, kControlDim>> clone() const final { return clone_model(); }
};

}  // namespace has
