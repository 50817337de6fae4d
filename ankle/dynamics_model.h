// The ankle as a plant of the engine: x+ = F(x, u) of the 5 states and 3 controls of
// paper eq. (8), and its Jacobians (eqs. 11 to 13). Two implementations:
// AnalyticDynamics (the Eigen reference, exact Jacobians) and MujocoDynamics (mj_step on
// the MJCF, mjd_transitionFD). Beyond the engine's Plant it has the ankle's one setting
// that planning changes: the slack law of the strings (the continuation's smooth flag).
#pragma once

#include <memory>

#include "engine/plant.h"
#include "model/plant_parameters.h"
#include "model/plant_types.h"

namespace has {

class DynamicsModel : public engine::Plant<kStateDim, kControlDim> {
 public:
  // The slack law the model evaluates; the continuation changes it.
  virtual void set_slack(SlackLaw law, double width) = 0;

  // An independent copy (own scratch memory), for another thread or a multi-start.
  virtual std::unique_ptr<DynamicsModel> clone_model() const = 0;

  std::unique_ptr<engine::Plant<kStateDim, kControlDim>> clone() const final { return clone_model(); }
};

}  // namespace has
