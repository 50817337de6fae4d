#include <gtest/gtest.h>

#include "analysis/band_power.h"
#include "analysis_test_support.h"

namespace has::analysis {
namespace {

using testing::expect_refused;
using testing::sines;

// N = 200, dt = 0.01: bins every 0.5 Hz up to 50 Hz, octave edges 0, 1, 2, ..., 64 Hz.
// The muscles carry a mean (bins 0 and 1 under Hann: the band [0, 1)) and sines at 3 and
// 20 Hz, the motor sines at the same frequencies: each sine's three Hann bins lie inside
// one band ([2, 4) and [16, 32)), so the motor's share there is B^2 / (A^2 + B^2)
// exactly (to round-off), 0 in [0, 1), and the bands between hold only round-off: none.
TEST(BandPowers, GiveTheMotorsShareOfEachOctave) {
  const double a1 = 1.9, a2 = 0.45, b1 = 0.35, b2 = 1.25;
  const TorqueSpectra s = torque_spectra(sines(200, 0.7, {{a1, 6}, {a2, 40}}),
                                         sines(200, 0.0, {{b1, 6}, {b2, 40}}), 0.01);
  const std::vector<double> edges = octave_band_edges(s);
  ASSERT_EQ(edges, (std::vector<double>{0, 1, 2, 4, 8, 16, 32, 64}));
  const std::vector<BandPower> bands = band_powers(s, edges);
  ASSERT_EQ(bands.size(), 7u);
  // Round-off of the FFT relative to the whole power, as in test_spectrum.cpp.
  constexpr double kRoundOff = 1e-12;
  ASSERT_TRUE(bands[0].motor_share.has_value());
  EXPECT_NEAR(*bands[0].motor_share, 0.0, kRoundOff);
  EXPECT_NEAR(bands[0].power_a, 0.49, kRoundOff);
  ASSERT_TRUE(bands[2].motor_share.has_value());
  EXPECT_NEAR(*bands[2].motor_share, b1 * b1 / (a1 * a1 + b1 * b1), kRoundOff);
  EXPECT_NEAR(bands[2].power_m, b1 * b1 / 2.0, kRoundOff);
  ASSERT_TRUE(bands[5].motor_share.has_value());
  EXPECT_NEAR(*bands[5].motor_share, b2 * b2 / (a2 * a2 + b2 * b2), kRoundOff);
  for (std::size_t b : {1u, 3u, 4u, 6u})
    EXPECT_FALSE(bands[b].motor_share.has_value()) << "band " << b;
}

// The octave bands hold every bin exactly once, whatever the grid: their powers add up
// to the spectra's, and the first band holds bin 1 (where Hann puts part of the mean).
TEST(BandPowers, OctavesCoverEveryBinOnce) {
  for (double dt : {0.01, 0.0125, 0.003}) {
    for (std::size_t size : {151u, 64u, 333u}) {
      const TorqueSpectra s = torque_spectra(sines(size, 0.2, {{1.0, 3.3}, {0.5, 17.2}}),
                                             sines(size, 0.1, {{0.4, 9.7}}), dt);
      const std::vector<double> edges = octave_band_edges(s);
      EXPECT_GT(edges[1], s.frequency[1]);
      EXPECT_GT(edges.back(), s.frequency.back());
      double a = 0.0, m = 0.0, band_a = 0.0, band_m = 0.0;
      for (std::size_t k = 0; k < s.frequency.size(); ++k) a += s.power_a[k], m += s.power_m[k];
      for (const BandPower& b : band_powers(s, edges)) band_a += b.power_a, band_m += b.power_m;
      EXPECT_NEAR(band_a, a, 1e-12 * a) << "N = " << size << ", dt = " << dt;
      EXPECT_NEAR(band_m, m, 1e-12 * m) << "N = " << size << ", dt = " << dt;
    }
  }
}

TEST(BandPowers, RefuseEdgesThatAreNotIncreasing) {
  const TorqueSpectra s = torque_spectra(sines(32, 0.0, {{1.0, 3}}), sines(32, 0.0, {{1.0, 5}}), 0.01);
  expect_refused([&] { band_powers(s, {0.0}); }, "band edges: needs at least 2 samples");
  expect_refused([&] { band_powers(s, {0.0, 4.0, 4.0}); }, "band edges: edge 2 is not above edge 1");
  expect_refused([&] { band_powers(s, {0.0, std::nan("")}); }, "band edges: sample 1 is not finite");
}

}  // namespace
}  // namespace has::analysis
