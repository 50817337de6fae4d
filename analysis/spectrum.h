// One-sided power spectra of real series sampled at a fixed step (periodograms).
//
// A series x_0 .. x_{N-1} sampled every dt seconds is multiplied by a window w_n and
// transformed, X_k = sum_n w_n x_n exp(-2 pi i k n / N) (Eigen's FFT module, any N).
// The spectrum has the bins k = 0 .. floor(N / 2) at f_k = k / (N dt) Hz, and
//   power_k = c_k |X_k|^2 / (N sum_n w_n^2),  c_k = 1 at k = 0 and at k = N / 2
//                                                  (even N), else 2,
// the power per bin in the series' unit squared (N^2 m^2 for a torque), so that
// (Parseval) sum_k power_k = sum_n (w_n x_n)^2 / sum_n w_n^2, the window-weighted mean
// square of the series. With either window a sine of amplitude A centred on bin m
// (0 < m < N / 2) has a total power of A^2 / 2; the rectangular window puts all of it in
// bin m, the periodic Hann window A^2 / 3 in bin m and A^2 / 12 in each neighbour.
//
// The mean is not removed: it is the static torque, the slowest part of the split the
// muscles are meant to carry (docs/spectra.md). It appears in bin 0 (and bin 1 with Hann).
#pragma once

#include <vector>

namespace has::analysis {

// Power at most this fraction of a spectrum's whole power is round-off, not signal: far
// above a double FFT's round-off (about 1e-30 of the whole), far below any torque a plan
// applies on purpose. Crossover and band shares ignore it.
inline constexpr double kNegligiblePower = 1e-12;

enum class Window {
  hann,         // periodic Hann, w_n = (1 - cos(2 pi n / N)) / 2: leakage (amplitude) falls
                // off as 1/f^3, for series that are not periodic over their length (a plan)
  rectangular,  // w_n = 1: no weighting of the ends, but leakage only as 1/f
};

const char* to_string(Window window);

struct PowerSpectrum {
  std::vector<double> frequency;  // f_k = k / (N dt) [Hz], k = 0 .. floor(N / 2)
  std::vector<double> power;      // power_k as above, >= 0
};

// The spectrum of `series` (named `name` in errors). Throws AnalysisError for fewer
// than 2 samples, a sample that is not finite, or dt not finite and positive.
PowerSpectrum power_spectrum(const std::vector<double>& series, double dt, Window window,
                             const char* name = "series");

// The spectra of the muscles' net torque tau_a and the motor's torque tau_m, on one
// frequency grid.
struct TorqueSpectra {
  Window window = Window::hann;
  std::vector<double> frequency;  // [Hz]
  std::vector<double> power_a;    // tau_a's power per bin [N^2 m^2]
  std::vector<double> power_m;    // tau_m's
};

// Throws AnalysisError as power_spectrum does, and when the lengths differ.
TorqueSpectra torque_spectra(const std::vector<double>& tau_a, const std::vector<double>& tau_m,
                             double dt, Window window = Window::hann);

}  // namespace has::analysis
