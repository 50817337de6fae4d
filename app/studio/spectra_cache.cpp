#include "app/studio/spectra_cache.h"

#include "analysis/series_check.h"

namespace has::studio {

const std::optional<PlanSpectra>& SpectraCache::get(const std::shared_ptr<const PublishedPlan>& plan,
                                                    double dt, const PlantParameters& parameters,
                                                    int plant_generation) {
  if (computations_ > 0 && plan == plan_ && plant_generation == plant_generation_ && dt == dt_)
    return spectra_;
  plan_ = plan;
  plant_generation_ = plant_generation;
  dt_ = dt;
  spectra_.reset();
  ++computations_;
  if (!plan) return spectra_;
  try {
    spectra_ = plan_spectra(plan->result.best.plan.states, dt, parameters);
  } catch (const analysis::AnalysisError&) {
    // No spectrum for this plan; the plot says so.
  }
  return spectra_;
}

}  // namespace has::studio
