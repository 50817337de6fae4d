#include "analysis/tracking_error.h"

#include <cmath>

#include "analysis/series_check.h"

namespace has::analysis {

double rms_tracking_error(const std::vector<double>& theta, const std::vector<double>& reference) {
  check_same_length(theta, "theta", reference, "reference");
  check_series(theta, "theta", 1);
  check_series(reference, "reference", 1);
  double sum = 0.0;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    const double e = theta[k] - reference[k];
    sum += e * e;
  }
  return std::sqrt(sum / double(theta.size()));
}

}  // namespace has::analysis
