#include "analysis/series_check.h"

#include <cmath>
#include <sstream>

namespace has::analysis {

void check_series(const std::vector<double>& series, const std::string& name,
                  std::size_t min_size) {
  if (series.size() < min_size)
    throw AnalysisError(name + ": needs at least " + std::to_string(min_size) +
                        " samples, got " + std::to_string(series.size()));
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (!std::isfinite(series[k]))
      throw AnalysisError(name + ": sample " + std::to_string(k) + " is not finite");
  }
}

void check_same_length(const std::vector<double>& a, const std::string& a_name,
                       const std::vector<double>& b, const std::string& b_name) {
  if (a.size() != b.size())
    throw AnalysisError(a_name + " and " + b_name + ": lengths differ (" +
                        std::to_string(a.size()) + " and " + std::to_string(b.size()) + ")");
}

void check_sample_time(double dt) {
  if (!std::isfinite(dt) || dt <= 0.0) {
    std::ostringstream message;
    message << "dt: the sample time must be finite and positive, got " << dt;
    throw AnalysisError(message.str());
  }
}

}  // namespace has::analysis
