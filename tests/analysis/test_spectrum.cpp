#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/spectrum.h"
#include "analysis_test_support.h"

namespace has::analysis {
namespace {

using testing::expect_refused;
using testing::Sine;
using testing::sines;

// Round-off of a double FFT of a few hundred samples of order-one values, relative to
// the whole power: about 1e-15; 1e-12 leaves room without hiding a wrong factor (a
// missing mirror bin, a wrong normalisation or window energy is wrong by 1e-3 or more).
constexpr double kRoundOff = 1e-12;

double hann(std::size_t n, std::size_t size) {
  return std::pow(std::sin(std::numbers::pi * double(n) / double(size)), 2);  // (1 - cos) / 2
}

double sum(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

// Parseval: the one-sided powers sum to the window-weighted mean square, for odd and
// even lengths that are not powers of two, with both windows, on a series that is no
// sine (an offset, a ramp and two sines off the bins).
TEST(PowerSpectrum, SumsToTheWindowWeightedMeanSquare) {
  for (std::size_t size : {150u, 151u, 97u, 1000u}) {
    std::vector<double> x = sines(size, 0.45, {{1.3, 7.4}, {0.27, 23.81}});
    for (std::size_t n = 0; n < size; ++n) x[n] += 0.002 * double(n);
    for (Window window : {Window::hann, Window::rectangular}) {
      double weighted = 0.0, energy = 0.0;
      for (std::size_t n = 0; n < size; ++n) {
        const double w = window == Window::hann ? hann(n, size) : 1.0;
        weighted += w * w * x[n] * x[n];
        energy += w * w;
      }
      const PowerSpectrum s = power_spectrum(x, 0.013, window);
      ASSERT_EQ(s.power.size(), size / 2 + 1);
      EXPECT_NEAR(sum(s.power), weighted / energy, kRoundOff * weighted / energy)
          << "N = " << size << ", " << to_string(window);
      EXPECT_DOUBLE_EQ(s.frequency[1], 1.0 / (double(size) * 0.013));
      EXPECT_DOUBLE_EQ(s.frequency.back(), double(size / 2) / (double(size) * 0.013));
    }
  }
}

// Two bin-centred sines of distinct amplitudes and a mean, N = 150 (not a power of
// two): the periodic Hann window's transform is three bins wide (1/2, 1, 1/2 of the
// centre), so each sine puts exactly A^2/3 in its bin and A^2/12 in each neighbour, the
// mean c^2 * 2/3 in bin 0 and c^2/3 in bin 1, and every other bin holds round-off.
TEST(PowerSpectrum, HannPutsABinCentredSineInItsBinAndTwoNeighbours) {
  const std::size_t size = 150;
  const double dt = 0.01, a1 = 1.7, a2 = 0.35, mean = 0.4;
  const PowerSpectrum s = power_spectrum(sines(size, mean, {{a1, 9}, {a2, 31}}), dt, Window::hann);
  std::vector<double> expected(size / 2 + 1, 0.0);
  expected[0] = mean * mean * 2.0 / 3.0;
  expected[1] = mean * mean / 3.0;
  expected[9] = a1 * a1 / 3.0;
  expected[8] = expected[10] = a1 * a1 / 12.0;
  expected[31] = a2 * a2 / 3.0;
  expected[30] = expected[32] = a2 * a2 / 12.0;
  const double whole = sum(expected);
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(s.power[k], expected[k], kRoundOff * whole) << "bin " << k;
  EXPECT_DOUBLE_EQ(s.frequency[9], 6.0);  // 9 / (150 * 0.01 s)
  EXPECT_NEAR(whole, mean * mean + a1 * a1 / 2.0 + a2 * a2 / 2.0, kRoundOff);
}

// The rectangular window puts a bin-centred sine's A^2/2 in its one bin, and at the
// Nyquist bin of an even length (unpaired, so not doubled) the whole A^2 of a cosine.
TEST(PowerSpectrum, RectangularPutsABinCentredSineInOneBin) {
  const std::size_t size = 128 + 36;
  std::vector<double> x = sines(size, 0.0, {{0.8, 12}});
  for (std::size_t n = 0; n < size; ++n) x[n] += 0.6 * (n % 2 == 0 ? 1.0 : -1.0);
  const PowerSpectrum s = power_spectrum(x, 0.002, Window::rectangular);
  for (std::size_t k = 0; k < s.power.size(); ++k) {
    const double expected = k == 12 ? 0.32 : k == size / 2 ? 0.36 : 0.0;
    EXPECT_NEAR(s.power[k], expected, kRoundOff) << "bin " << k;
  }
}

// A sine between bins peaks at the nearest bin, and its power is still A^2/2: Hann
// spreads it over a few bins but loses nothing. The only difference is the window's
// transform at twice the frequency (the sine's two images meeting), below 1e-4 at 25
// bins for Hann; 1e-4 relative is that bound.
TEST(PowerSpectrum, AnOffBinSinePeaksAtTheNearestBinWithItsWholePower) {
  const std::size_t size = 151;  // a prime: Eigen's FFT's generic butterfly
  for (double bin : {12.3, 12.7, 40.45}) {
    const double amplitude = 2.2;
    const PowerSpectrum s = power_spectrum(sines(size, 0.0, {{amplitude, bin}}), 0.01, Window::hann);
    const auto peak = std::max_element(s.power.begin(), s.power.end()) - s.power.begin();
    EXPECT_EQ(peak, std::lround(bin)) << "sine at bin " << bin;
    EXPECT_NEAR(sum(s.power), amplitude * amplitude / 2.0, 1e-4 * amplitude * amplitude / 2.0)
        << "sine at bin " << bin;
  }
}

TEST(PowerSpectrum, RefusesBadInputNamingIt) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> good = {1.0, 2.0, 3.0};
  expect_refused([] { power_spectrum({}, 0.01, Window::hann, "tau_a"); },
                 "tau_a: needs at least 2 samples, got 0");
  expect_refused([] { power_spectrum({1.0}, 0.01, Window::hann, "tau_a"); },
                 "tau_a: needs at least 2 samples, got 1");
  expect_refused([&] { power_spectrum({1.0, 2.0, 3.0, nan}, 0.01, Window::hann, "tau_m"); },
                 "tau_m: sample 3 is not finite");
  expect_refused([&] { power_spectrum({1.0, -inf}, 0.01, Window::rectangular, "tau_m"); },
                 "tau_m: sample 1 is not finite");
  for (double dt : {0.0, -0.01, nan, inf})
    expect_refused([&] { power_spectrum(good, dt, Window::hann); }, "dt: the sample time");
  expect_refused([&] { torque_spectra(good, {1.0, 2.0}, 0.01); },
                 "tau_a and tau_m: lengths differ (3 and 2)");
  expect_refused([&] { torque_spectra(good, {1.0, nan, 2.0}, 0.01); },
                 "tau_m: sample 1 is not finite");
}

TEST(TorqueSpectra, IsEachTorquesSpectrumOnOneGrid) {
  const std::vector<double> tau_a = sines(120, 0.9, {{1.1, 4}});
  const std::vector<double> tau_m = sines(120, -0.2, {{0.3, 25}});
  const TorqueSpectra both = torque_spectra(tau_a, tau_m, 0.02, Window::rectangular);
  const PowerSpectrum a = power_spectrum(tau_a, 0.02, Window::rectangular);
  const PowerSpectrum m = power_spectrum(tau_m, 0.02, Window::rectangular);
  EXPECT_EQ(both.window, Window::rectangular);
  EXPECT_EQ(both.frequency, a.frequency);
  EXPECT_EQ(both.power_a, a.power);
  EXPECT_EQ(both.power_m, m.power);
}

}  // namespace
}  // namespace has::analysis
