// The spectra of the studio's current plan (app/plan_spectra.h), computed once per plan
// and plant rather than once per frame: the spectrum plot reads them every frame.
#pragma once

#include <memory>
#include <optional>

#include "app/plan_spectra.h"
#include "ankle/planner_thread.h"

namespace has::studio {

class SpectraCache {
 public:
  // The spectra of `plan`'s states at step `dt` under `parameters`, the ones of the last
  // call while the plan (the same published object) and `plant_generation` are the
  // same. None without a plan or for a plan analysis/ refuses (too short, not finite).
  const std::optional<PlanSpectra>& get(const std::shared_ptr<const PublishedPlan>& plan, double dt,
                                        const PlantParameters& parameters, int plant_generation);
  int computations() const { return computations_; }  // how often get() computed

 private:
  std::shared_ptr<const PublishedPlan> plan_;  // held, so its address cannot be reused
  int plant_generation_ = -1;
  double dt_ = 0.0;
  std::optional<PlanSpectra> spectra_;
  int computations_ = 0;
};

}  // namespace has::studio
