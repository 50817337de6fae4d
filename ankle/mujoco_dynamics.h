// The MJCF itself as a DynamicsModel: a step is mj_step with the actuator callbacks,
// the Jacobians are MuJoCo's finite differences (mjd_transitionFD, centred).
//
// It owns a private copy of the mjModel, so the caller's model is never changed and
// copies can run on other threads. In that copy the timestep is the plan's dt and
// control clamping is off: the solver keeps controls in their box itself, and finite
// differences at a bound (vv = 0 is common) must see both sides of it. Contacts are
// disabled there too (the ankle has none), and no step computes the display geometry:
// the tendons have empty paths, and each geom and site sits in its body's frame.
#pragma once

#include <mujoco/mujoco.h>

#include "ankle/dynamics_model.h"
#include "model/ankle_model.h"

namespace has {

class MujocoDynamics final : public DynamicsModel {
 public:
  // Throws ModelError if `model` is not the hybrid ankle.
  MujocoDynamics(const mjModel* model, double dt);

  State step(const State& x, const Control& u) override;
  void linearize(const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) override;
  double dt() const override { return model_->opt.timestep; }
  void set_slack(SlackLaw law, double width) override;
  std::unique_ptr<DynamicsModel> clone_model() const override;
  // The MJCF's parameters under the reference's kMujocoEuler scheme (what mj_step does
  // here, checked in tests/model against MuJoCo).
  std::optional<ReferencePlant> reference_plant() const override;

 private:
  struct Unchecked {};
  MujocoDynamics(Unchecked, const mjModel* planning_copy);
  void load(const State& x, const Control& u);

  ModelPtr model_;
  DataPtr data_;
};

}  // namespace has
