#include "app/plan_spectra.h"

#include <algorithm>

#include "app/output_files.h"
#include "model/reference_dynamics.h"

namespace has {

TorqueSeries torque_series(const std::vector<State>& states, const PlantParameters& parameters) {
  TorqueSeries series;
  series.tau_a.reserve(states.size());
  series.tau_m.reserve(states.size());
  for (const State& x : states) {
    const JointTorques torques = joint_torques(parameters, x);
    series.tau_a.push_back(torques.tau_a);
    series.tau_m.push_back(torques.tau_m);
  }
  return series;
}

PlanSpectra plan_spectra(const std::vector<State>& states, double dt,
                         const PlantParameters& parameters) {
  const TorqueSeries series = torque_series(states, parameters);
  PlanSpectra out;
  out.spectra = analysis::torque_spectra(series.tau_a, series.tau_m, dt, analysis::Window::hann);
  out.crossover = analysis::torque_crossover(out.spectra);
  out.bands = analysis::band_powers(out.spectra, analysis::octave_band_edges(out.spectra));
  return out;
}

double log_plot_floor(const analysis::TorqueSpectra& spectra) {
  double largest = 0.0;
  for (std::size_t k = 1; k < spectra.frequency.size(); ++k)
    largest = std::max({largest, spectra.power_a[k], spectra.power_m[k]});
  return largest > 0.0 ? analysis::kNegligiblePower * largest : 1e-300;
}

std::string spectra_csv(const analysis::TorqueSpectra& spectra) {
  std::string csv = "f,power_tau_a,power_tau_m\n";
  for (std::size_t k = 0; k < spectra.frequency.size(); ++k) {
    csv += format_double(spectra.frequency[k]) + ',' + format_double(spectra.power_a[k]) + ',' +
           format_double(spectra.power_m[k]) + '\n';
  }
  return csv;
}

nlohmann::json spectra_summary(const PlanSpectra& s) {
  nlohmann::json bands = nlohmann::json::array();
  for (const analysis::BandPower& b : s.bands) {
    bands.push_back({{"f_begin_hz", b.f_begin},
                     {"f_end_hz", b.f_end},
                     {"power_tau_a", b.power_a},
                     {"power_tau_m", b.power_m},
                     {"motor_share", b.motor_share ? nlohmann::json(*b.motor_share) : nlohmann::json()}});
  }
  const std::size_t bins = s.spectra.frequency.size();
  return {{"file", "spectra.csv"},
          {"window", analysis::to_string(s.spectra.window)},
          {"mean_removed", false},
          {"bins", bins},
          {"df_hz", bins > 1 ? s.spectra.frequency[1] : 0.0},
          {"crossover_hz", s.crossover.frequency_hz ? nlohmann::json(*s.crossover.frequency_hz)
                                                    : nlohmann::json()},
          {"crossover_sign_changes", s.crossover.sign_changes},
          {"compared_bins", s.crossover.compared_bins},
          {"bands", bands}};
}

}  // namespace has
