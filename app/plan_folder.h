// A plan folder read back (`plan`, a sweep's results/NAME, a reproduce run): what its
// figure draws, taken from the folder's own files only, so that `hybrid-studio figure`
// works on any plan folder without the scenario or the model it was planned with.
//   summary.json    settings.dt, settings.x_des (the reference of a point-to-point
//                   plan), settings.name, spectra.window, tracking.reference;
//   trajectory.csv  t, theta, tau_a, tau_m and, for a tracking plan, theta_ref;
//   spectra.csv     f, power_tau_a, power_tau_m (the crossover is computed from them,
//                   by the function that wrote summary.json's).
#pragma once

#include <stdexcept>
#include <string>

#include "app/tracking_figure.h"

namespace has {

// A missing, unreadable or malformed file of a plan folder; the message names the
// file (and the line and column where one is at fault).
class PlanFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PlanFolder {
  std::string title;      // the plan's name and its reference kind
  TrackingSeries series;  // angle, reference and torques at the N + 1 knots
  PlanSpectra spectra;    // spectra.csv and its crossover (no bands)
};

// Throws PlanFolderError; also when the files cannot be of one plan (spectra.csv's bin
// count is not that of trajectory.csv's rows).
PlanFolder read_plan_folder(const std::string& folder);

}  // namespace has
