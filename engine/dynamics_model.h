// The discrete dynamics the solver plans through: x+ = F(x, u) and its Jacobians
// (paper eqs. 11 to 13). Two implementations: AnalyticDynamics (the Eigen reference,
// exact Jacobians) and MujocoDynamics (mj_step on the MJCF, mjd_transitionFD).
#pragma once

#include <memory>

#include "model/plant_parameters.h"
#include "model/plant_types.h"

namespace has {

class DynamicsModel {
 public:
  virtual ~DynamicsModel() = default;

  // One step of length dt(). Not const: a back-end may use scratch memory.
  virtual State step(const State& x, const Control& u) = 0;

  // The Jacobians A = d(x+)/dx and B = d(x+)/du of one step at (x, u). The solver has
  // the step itself already (from its rollout), so this does not return it.
  virtual void linearize(const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) = 0;

  virtual double dt() const = 0;

  // The slack law the model evaluates; the solver's continuation changes it.
  virtual void set_slack(SlackLaw law, double width) = 0;

  // An independent copy (own scratch memory), for another thread or a multi-start.
  virtual std::unique_ptr<DynamicsModel> clone() const = 0;
};

}  // namespace has
