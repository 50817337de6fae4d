// The analytic reference model (model/reference_dynamics.h) as a DynamicsModel.
#pragma once

#include "ankle/dynamics_model.h"
#include "model/reference_dynamics.h"

namespace has {

class AnalyticDynamics final : public DynamicsModel {
 public:
  AnalyticDynamics(const PlantParameters& params, DiscreteScheme scheme, double dt);

  State step(const State& x, const Control& u) override;
  void linearize(const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) override;
  double dt() const override { return dt_; }
  void set_slack(SlackLaw law, double width) override;
  std::unique_ptr<DynamicsModel> clone_model() const override;
  std::optional<ReferencePlant> reference_plant() const override { return ReferencePlant{params_, scheme_, dt_}; }

  const PlantParameters& parameters() const { return params_; }
  DiscreteScheme scheme() const { return scheme_; }

 private:
  PlantParameters params_;
  DiscreteScheme scheme_;
  double dt_;
};

}  // namespace has
