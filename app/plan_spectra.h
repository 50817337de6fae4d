// What a plan's torques say about the split (analysis/): the spectra of tau_a and
// tau_m over the plan's N + 1 states (the tau_a and tau_m columns of trajectory.csv),
// the crossover frequency and the motor's share per octave, and their files:
// spectra.csv and the "spectra" object of summary.json (docs/spectra.md).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "analysis/band_power.h"
#include "analysis/crossover.h"
#include "analysis/spectrum.h"
#include "model/plant_parameters.h"
#include "model/plant_types.h"

namespace has {

struct PlanSpectra {
  analysis::TorqueSpectra spectra;  // Hann window, mean kept
  analysis::Crossover crossover;
  std::vector<analysis::BandPower> bands;  // octave bands
};

// tau_a and tau_m at every state, under `parameters` (joint_torques).
struct TorqueSeries {
  std::vector<double> tau_a, tau_m;
};
TorqueSeries torque_series(const std::vector<State>& states, const PlantParameters& parameters);

// Throws analysis::AnalysisError for fewer than 2 states, a torque that is not finite
// or dt not positive.
PlanSpectra plan_spectra(const std::vector<State>& states, double dt,
                         const PlantParameters& parameters);

// Where a log-axis plot of the spectra draws bins of round-off: kNegligiblePower of the
// largest power above 0 Hz (a log axis has no zero), or 1e-300 when there is none.
double log_plot_floor(const analysis::TorqueSpectra& spectra);

// The header f,power_tau_a,power_tau_m, then one row per bin; numbers read back as the
// same doubles.
std::string spectra_csv(const analysis::TorqueSpectra& spectra);

// {"file", "window", "mean_removed", "bins", "df_hz", "crossover_hz" (null for
// none), "crossover_sign_changes", "compared_bins", "bands": [{"f_begin_hz",
// "f_end_hz", "power_tau_a", "power_tau_m", "motor_share" (null without power)}]}.
nlohmann::json spectra_summary(const PlanSpectra& spectra);

}  // namespace has
