// The checks every analysis function makes of its input series, with one wording.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace has::analysis {

// Bad input to an analysis function; the message names the argument and the problem.
class AnalysisError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws AnalysisError unless `series` holds at least `min_size` samples, all finite.
void check_series(const std::vector<double>& series, const std::string& name,
                  std::size_t min_size);

// Throws AnalysisError unless the two series have the same length.
void check_same_length(const std::vector<double>& a, const std::string& a_name,
                       const std::vector<double>& b, const std::string& b_name);

// Throws AnalysisError unless dt is finite and positive.
void check_sample_time(double dt);

}  // namespace has::analysis
