// How closely an angle follows its reference.
#pragma once

#include <vector>

namespace has::analysis {

// sqrt(mean_k (theta_k - reference_k)^2) [rad], over samples of equal spacing. Throws
// AnalysisError for an empty series, a sample that is not finite, or lengths that differ.
double rms_tracking_error(const std::vector<double>& theta, const std::vector<double>& reference);

}  // namespace has::analysis
