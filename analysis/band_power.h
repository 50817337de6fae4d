// The torque power of the muscles and the motor in frequency bands, and the motor's
// share of it per band.
#pragma once

#include <optional>
#include <vector>

#include "analysis/spectrum.h"

namespace has::analysis {

// The bins with f_begin <= f_k < f_end.
struct BandPower {
  double f_begin = 0.0;  // [Hz]
  double f_end = 0.0;
  double power_a = 0.0;  // the sum of tau_a's bins in the band [N^2 m^2]
  double power_m = 0.0;
  // power_m / (power_a + power_m); none when the band's power is at most
  // kNegligiblePower of the whole spectrum's (round-off has no share).
  std::optional<double> motor_share;
};

// Octave bands that hold every bin of `spectra` exactly once: [0, e), [e, 2e), [2e, 4e),
// ... up to the first edge above the highest bin, where e is the lowest power of two
// (in Hz) above the first non-zero bin (so the mean, which Hann puts in bins 0 and 1,
// stays in the first band).
std::vector<double> octave_band_edges(const TorqueSpectra& spectra);

// The power in each band [edges[b], edges[b + 1]). Throws AnalysisError unless the
// edges are finite and increasing, at least two.
std::vector<BandPower> band_powers(const TorqueSpectra& spectra, const std::vector<double>& edges);

}  // namespace has::analysis
