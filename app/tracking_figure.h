// The tracking figure of a plan: the reference and the executed angle, the two torques
// over time, and their power spectra on log-log axes with the crossover marked.
#pragma once

#include <string>
#include <vector>

#include "app/plan_spectra.h"
#include "plot/figure.h"

namespace has {

struct TrackingSeries {
  double dt = 0.0;                 // sample time [s]
  std::vector<double> theta;       // the executed (or planned) angle [rad]
  std::vector<double> reference;   // its reference [rad], as long as theta
  TorqueSeries torques;            // tau_a, tau_m [N m], as long as theta
};

// Three stacked panels. The spectra are drawn as log10 of frequency and power (bin 0,
// at 0 Hz, has no place on a log axis and is left out; its power is the mean's), the
// axis labels say so, bins of round-off are drawn at log_plot_floor, and the crossover
// is a vertical line. Throws
// analysis::AnalysisError when the series' lengths differ or one is not finite.
plot::Figure tracking_figure(const TrackingSeries& series, const PlanSpectra& spectra,
                             const std::string& title);

// Draws tracking_figure into a PNG at `path` (plot::write_png: whole or not at all).
void write_tracking_figure(const std::string& path, const TrackingSeries& series,
                           const PlanSpectra& spectra, const std::string& title);

}  // namespace has
