#include <gtest/gtest.h>

#include "analysis/crossover.h"
#include "analysis_test_support.h"

namespace has::analysis {
namespace {

using testing::sines;

TorqueSpectra spectra_of(std::vector<double> power_a, std::vector<double> power_m, double df) {
  TorqueSpectra s;
  for (std::size_t k = 0; k < power_a.size(); ++k) s.frequency.push_back(df * double(k));
  s.power_a = std::move(power_a);
  s.power_m = std::move(power_m);
  return s;
}

// Two spectra whose tails cross where it is known in closed form: over K bins,
// power_a_k = a (2 (K - k) - 1) / K falls linearly and power_m_k = b is flat, so
// T_a(k) = a (K - k)^2 / K and T_m(k) = b (K - k), and the motor's tail is the larger
// exactly for k > K (1 - b / a) = 126.67 with K = 200, a = 3, b = 1.1: bin 127.
TEST(TorqueCrossover, IsWhereTheTailsCrossAnalytically) {
  const int bins = 200;
  const double a = 3.0, b = 1.1, df = 0.37;
  std::vector<double> power_a, power_m;
  for (int k = 0; k < bins; ++k) {
    power_a.push_back(a * (2.0 * (bins - k) - 1.0) / bins);
    power_m.push_back(b);
  }
  const Crossover c = torque_crossover(spectra_of(power_a, power_m, df));
  ASSERT_TRUE(c.frequency_hz.has_value());
  EXPECT_DOUBLE_EQ(*c.frequency_hz, 127 * df);
  EXPECT_EQ(c.sign_changes, 1);
  EXPECT_EQ(c.compared_bins, bins);
}

// From torques: the muscles carry a mean and a large slow sine (bin 5), the motor a
// small slow sine and the larger fast one (bin 40), N = 180 under Hann. With A, B the
// muscles' and the motor's amplitudes, the tails at bin 6 (the slow sine's upper
// neighbour) are A1^2/12 + A2^2/2 = 0.5208 > B1^2/12 + B2^2/2 = 0.435, and from bin 7
// only the fast sine is left, where the motor's is larger: f_c = 7 / (N dt). Above bin
// 41 both tails are round-off and not compared.
TEST(TorqueCrossover, OfTwoSineTorquesIsAboveTheSlowSine) {
  const std::size_t size = 180;
  const double dt = 0.01;
  const std::vector<double> tau_a = sines(size, 0.8, {{2.3, 5}, {0.4, 40}});
  const std::vector<double> tau_m = sines(size, 0.0, {{0.6, 5}, {0.9, 40}});
  const Crossover c = torque_crossover(torque_spectra(tau_a, tau_m, dt));
  ASSERT_TRUE(c.frequency_hz.has_value());
  EXPECT_DOUBLE_EQ(*c.frequency_hz, 7.0 / (size * dt));
  EXPECT_EQ(c.sign_changes, 1);
  EXPECT_EQ(c.compared_bins, 42);
}

TEST(TorqueCrossover, IsNoneWhenTheMotorNeverLeads) {
  const std::vector<double> tau_a = sines(160, 0.3, {{1.5, 6}, {0.7, 50}});
  std::vector<double> tau_m = tau_a;
  for (double& t : tau_m) t *= 0.5;
  const Crossover c = torque_crossover(torque_spectra(tau_a, tau_m, 0.01));
  EXPECT_FALSE(c.frequency_hz.has_value());
  EXPECT_EQ(c.sign_changes, 0);
  // Equal tails are a tie, which is the muscles': no crossover either.
  EXPECT_FALSE(torque_crossover(torque_spectra(tau_a, tau_a, 0.01)).frequency_hz.has_value());
  // No power at all: nothing compared, no crossover.
  const std::vector<double> zero(64, 0.0);
  const Crossover none = torque_crossover(torque_spectra(zero, zero, 0.01));
  EXPECT_FALSE(none.frequency_hz.has_value());
  EXPECT_EQ(none.compared_bins, 0);
}

TEST(TorqueCrossover, IsZeroWhenTheMotorLeadsEverywhere) {
  const std::vector<double> tau_a = sines(160, 0.3, {{1.5, 6}, {0.7, 50}});
  std::vector<double> tau_m = tau_a;
  for (double& t : tau_m) t *= -1.2;
  const Crossover c = torque_crossover(torque_spectra(tau_a, tau_m, 0.01));
  ASSERT_TRUE(c.frequency_hz.has_value());
  EXPECT_EQ(*c.frequency_hz, 0.0);
  EXPECT_EQ(c.sign_changes, 0);
}

// The lead changes hands twice: tails T_m = 10, 1, 1, 1, 1, 1, 1 and
// T_a = 6.5, 6.5, 6.5, 3.5, 0.5, 0.5, 0.5: the motor leads at bin 0, the muscles at 1 to
// 3, the motor from 4 on. The crossover is where the last lead begins, and the count
// says the split was not clean.
TEST(TorqueCrossover, WithManyCrossingsIsWhereTheMotorsLastLeadBegins) {
  const Crossover c = torque_crossover(
      spectra_of({0, 0, 3, 3, 0, 0, 0.5}, {9, 0, 0, 0, 0, 0, 1}, 1.5));
  ASSERT_TRUE(c.frequency_hz.has_value());
  EXPECT_DOUBLE_EQ(*c.frequency_hz, 6.0);
  EXPECT_EQ(c.sign_changes, 2);
}

}  // namespace
}  // namespace has::analysis
