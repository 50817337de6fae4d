// The tracking study (`hybrid-studio reproduce --study tracking`, docs/tracking.md):
// the three actuator sets follow sines of rising frequency, each planned by the
// default planner (plan_best), and for each frequency and set the RMS tracking error
// and the motor's share of the torque power say who carries what. It tests the
// paper's premise that the muscles should carry the slow torques and the motor the
// fast ones.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/planning.h"

namespace has {

struct TrackingStudyConfig {
  std::vector<double> frequencies_hz;  // the sines, each > 0
  std::vector<ActuatorSet> sets;       // planned in this order at each frequency
  double amplitude = 0.25;             // rad: about the gait profile's half range
  double offset = -0.07;               // rad: about the gait profile's middle
  double periods = 2.0;                // the horizon covers at least this many periods ...
  double min_horizon_s = 2.0;          // ... and at least this long
  double weight_theta = 100.0;         // Wx_run's angle weight [1/(rad^2 s)]
  double dt = 0.01;                    // the paper's step
};

// The study docs/tracking.md reports: seven log-spaced frequencies from 0.2 to 5 Hz,
// the three sets, the amplitude, offset, horizon and weight justified there.
TrackingStudyConfig default_tracking_study();

// The scenario of one run: start at rest on the reference's first angle with the
// actuators at their zero-command rest (P = 0, i = vc / Rm, eqs. 1 and 4), no
// terminal term (Wx = 0: the task is the whole path), Wx_run = (weight_theta, 0, ...),
// the paper's Wu, explicit Euler, hard slack flag, the analytic back-end. The horizon
// is a whole number of steps, max(periods / f, min_horizon_s) rounded up.
Scenario tracking_study_scenario(const TrackingStudyConfig& config, double frequency_hz, ActuatorSet set,
                                 const PlantParameters& parameters);

struct TrackingStudyRun {
  double frequency_hz = 0.0;
  ActuatorSet set = ActuatorSet::kHybrid;
  std::string name;               // its plan folder under the study's folder
  PlanOutcome plan;
  double rms_theta = 0.0;         // rad, over the N + 1 knots (summary.json's)
  double rms_theta_last_period = 0.0;  // rad, over the last period's knots (the start from rest behind)
  // The motor's share of the torque power in the octave centred on the sine,
  // [f / sqrt 2, f sqrt 2), of the plan's spectra (Hann): who carries the torque at
  // the reference's frequency. None when the band holds no power.
  std::optional<double> motor_share_at_f;
  // Its share of the torques' variance (all bins but 0 of the rectangular-window
  // spectra, which by Parseval hold exactly the variance): who carries the varying
  // torque at any frequency, the static (mean) torque left out.
  std::optional<double> motor_share_varying;
  // The cheapest of the set's own starts (not the warm starts from the other sets):
  // what a hybrid plan's search starts from for this set (ankle/best_optimum.h).
  double own_starts_cost = 0.0;
};

// Plans every (frequency, set) of `config` on `m` in order, logging each to `log`.
std::vector<TrackingStudyRun> run_tracking_study(const TrackingStudyConfig& config, const mjModel* m,
                                                 std::ostream& log);

// The markdown table: one row per frequency and set.
std::string tracking_study_markdown(const TrackingStudyConfig& config, const std::vector<TrackingStudyRun>& runs);

// Writes into `folder` (created if missing): each run's plan folder (NAME/summary.json,
// trajectory.csv, spectra.csv; the hybrid's also its tracking.png), tracking_study.md,
// tracking_study.json (every number) and tracking_study.png (RMS and motor share
// against log frequency). Throws OutputError or std::runtime_error naming the file.
void write_tracking_study(const TrackingStudyConfig& config, const std::vector<TrackingStudyRun>& runs,
                          const std::string& folder);

// run_tracking_study then write_tracking_study.
void reproduce_tracking_study(const TrackingStudyConfig& config, const std::string& folder, std::ostream& log);

}  // namespace has
