// The tracking study's figure: the RMS tracking error of each actuator set and the
// hybrid's motor share of the torque power, both against log10 of the sine's frequency.
#pragma once

#include <string>
#include <vector>

#include "app/tracking_study.h"
#include "plot/figure.h"

namespace has {

// Two stacked panels. The top one also draws A / sqrt 2, the RMS of not moving at all.
// The single sets' shares are 0 and 1 by their masks and are not drawn. Throws
// std::runtime_error when there are no runs.
plot::Figure tracking_study_figure(const std::vector<TrackingStudyRun>& runs, double amplitude);

void write_tracking_study_figure(const std::vector<TrackingStudyRun>& runs, double amplitude,
                                 const std::string& path);

}  // namespace has
