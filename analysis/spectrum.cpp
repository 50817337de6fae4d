#include "analysis/spectrum.h"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <numbers>

#include "analysis/series_check.h"

namespace has::analysis {
namespace {

double window_weight(Window window, std::size_t n, std::size_t size) {
  if (window == Window::rectangular) return 1.0;
  return 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * double(n) / double(size));
}

}  // namespace

const char* to_string(Window window) {
  return window == Window::hann ? "hann" : "rectangular";
}

PowerSpectrum power_spectrum(const std::vector<double>& series, double dt, Window window,
                             const char* name) {
  check_sample_time(dt);
  check_series(series, name, 2);
  const std::size_t size = series.size();
  std::vector<double> weighted(size);
  double window_energy = 0.0;
  for (std::size_t n = 0; n < size; ++n) {
    const double w = window_weight(window, n, size);
    weighted[n] = w * series[n];
    window_energy += w * w;
  }
  std::vector<std::complex<double>> transform;
  Eigen::FFT<double> fft;
  fft.fwd(transform, weighted);

  const std::size_t bins = size / 2 + 1;
  PowerSpectrum spectrum;
  spectrum.frequency.resize(bins);
  spectrum.power.resize(bins);
  const double scale = 1.0 / (double(size) * window_energy);
  for (std::size_t k = 0; k < bins; ++k) {
    // Bins 1 .. ceil(N/2) - 1 stand for themselves and their mirror N - k.
    const bool unpaired = k == 0 || 2 * k == size;
    spectrum.frequency[k] = double(k) / (double(size) * dt);
    spectrum.power[k] = (unpaired ? 1.0 : 2.0) * std::norm(transform[k]) * scale;
  }
  return spectrum;
}

TorqueSpectra torque_spectra(const std::vector<double>& tau_a, const std::vector<double>& tau_m,
                             double dt, Window window) {
  check_same_length(tau_a, "tau_a", tau_m, "tau_m");
  PowerSpectrum a = power_spectrum(tau_a, dt, window, "tau_a");
  PowerSpectrum m = power_spectrum(tau_m, dt, window, "tau_m");
  return {window, std::move(a.frequency), std::move(a.power), std::move(m.power)};
}

}  // namespace has::analysis
