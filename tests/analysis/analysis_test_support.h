// Synthetic series for the analysis tests: sines of known amplitude and frequency.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/series_check.h"

namespace has::analysis::testing {

struct Sine {
  double amplitude;
  double bin;  // frequency in bins of the series: f = bin / (N dt); need not be whole
};

// offset + sum of A sin(2 pi bin n / N + phase), n = 0 .. size - 1 (phase 0.3 rad, so
// no sine starts at a zero).
inline std::vector<double> sines(std::size_t size, double offset, const std::vector<Sine>& parts) {
  std::vector<double> x(size, offset);
  for (std::size_t n = 0; n < size; ++n) {
    for (const Sine& s : parts)
      x[n] += s.amplitude * std::sin(2.0 * std::numbers::pi * s.bin * double(n) / double(size) + 0.3);
  }
  return x;
}

// Runs `call`, which must throw AnalysisError with `expected` in its message.
inline void expect_refused(const std::function<void()>& call, const std::string& expected) {
  try {
    call();
    ADD_FAILURE() << "accepted; expected an error with \"" << expected << "\"";
  } catch (const AnalysisError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
        << "message \"" << e.what() << "\" lacks \"" << expected << "\"";
  }
}

}  // namespace has::analysis::testing
