// The crossover frequency of the torque split: above it the motor carries more of the
// torque power than the muscles.
//
// With the tails T_a(k) = sum_{j >= k} power_a_j and T_m(k) likewise (the power at and
// above f_k), the crossover is the lowest bin frequency f_c = f_k such that
// T_m(j) > T_a(j) for every compared bin j >= k: whatever cut-off above f_c one picks,
// the motor carries more torque power above it than the muscles. Bins whose combined
// tail T_a + T_m is at most kNegligiblePower of the whole power are not compared (they
// hold round-off, not torque; the tails only fall with k, so they are the top bins).
// There is none when the muscles' tail is at least the motor's at the highest compared
// bin, or when there is no power at all. Tails are used rather than single bins because
// a bin-by-bin comparison of two periodograms flips with every ripple.
#pragma once

#include <optional>

#include "analysis/spectrum.h"

namespace has::analysis {

struct Crossover {
  std::optional<double> frequency_hz;  // f_c; none as above
  // How often, over the compared bins from low to high, the sign of T_m - T_a changes
  // (a tie counts as the muscles'): 1 is a single clean crossover, 0 with a crossover
  // means the motor's tail is the larger from f = 0, more means the lead changes hands.
  int sign_changes = 0;
  int compared_bins = 0;  // the bins compared, 0 .. compared_bins - 1
};

Crossover torque_crossover(const TorqueSpectra& spectra);

}  // namespace has::analysis
