// The optimality benchmark's scenario generator (scenario/random_scenario.h): the same
// seed and index give the same scenario; every scenario of a 200-scenario suite is one
// the parser accepts (a round trip through the file format preserves it) and lies in
// the documented ranges; and the suite covers what the panel can set: all three
// actuator sets, both slack laws, both back-ends, both dt, non-zero start pressures
// and currents, horizons across [0.5, 3] s and weights across four decades.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "scenario/random_scenario.h"
#include "scenario/scenario_json.h"

namespace has {
namespace {

constexpr std::uint64_t kSeed = 2011;
constexpr int kCount = 200;

TEST(RandomScenario, IsAFunctionOfSeedAndIndex) {
  EXPECT_TRUE(same_scenario(random_scenario(kSeed, 17), random_scenario(kSeed, 17)));
  EXPECT_FALSE(same_scenario(random_scenario(kSeed, 17), random_scenario(kSeed, 18)));
  EXPECT_FALSE(same_scenario(random_scenario(kSeed, 17), random_scenario(kSeed + 1, 17)));
}

TEST(RandomScenario, EverySuiteMemberIsValidAndSurvivesTheFileFormat) {
  for (int k = 0; k < kCount; ++k) {
    const Scenario s = random_scenario(kSeed, k);
    ASSERT_EQ(check_scenario(s), "") << s.name;
    EXPECT_TRUE(same_scenario(parse_scenario(scenario_to_json(s), s.name), s)) << s.name;
  }
}

TEST(RandomScenario, FieldsLieInTheDocumentedRanges) {
  for (int k = 0; k < kCount; ++k) {
    const Scenario s = random_scenario(kSeed, k);
    EXPECT_GE(s.horizon_s, 0.5 - s.dt / 2) << s.name;
    EXPECT_LE(s.horizon_s, 3.0 + s.dt / 2) << s.name;
    EXPECT_LE(std::abs(s.x0[kTheta]), 1.2) << s.name;
    EXPECT_LE(std::abs(s.x0[kOmega]), 2.0) << s.name;
    for (int j : {kP1, kP2}) {
      EXPECT_GE(s.x0[j], 0.0) << s.name;
      EXPECT_LE(s.x0[j], 1.0) << s.name;
    }
    EXPECT_LE(std::abs(s.x_des[kTheta]), 0.8) << s.name;
    EXPECT_GE(s.Wx[kTheta], 1.0) << s.name;
    EXPECT_LE(s.Wx[kTheta], 1e4) << s.name;
    for (int j = 0; j < kControlDim; ++j) {
      EXPECT_GE(s.Wu[j], 1e-5) << s.name;
      EXPECT_LE(s.Wu[j], 1e-1) << s.name;
    }
    if (s.backend == Backend::kMujoco) {
      EXPECT_EQ(s.scheme, DiscreteScheme::kMujocoEuler) << s.name;
    }
  }
}

// Each category's expected count is p * 200 with p >= 0.1; a binomial count below a
// third of its mean has probability far under 1e-6 at these sizes, so a failure means
// the generator does not draw that category (the bug this catches), not bad luck.
TEST(RandomScenario, ASuiteCoversWhatThePanelCanSet) {
  std::map<std::string, int> seen;
  double shortest = 10.0, longest = 0.0, wu_lo = 1.0, wu_hi = 0.0;
  for (int k = 0; k < kCount; ++k) {
    const Scenario s = random_scenario(kSeed, k);
    ++seen[std::string(to_string(s.actuators))];
    ++seen[s.slack == SlackLaw::kHard ? "hard" : "smooth"];
    ++seen[std::string(to_string(s.backend))];
    ++seen[s.dt == 0.005 ? "dt 0.005" : "dt 0.01"];
    if (s.x0[kP1] > 0.0 || s.x0[kP2] > 0.0) ++seen["pressurised start"];
    if (s.x0[kCurrent] != 0.0) ++seen["current at start"];
    if (s.x_des[kTheta] != 0.0) ++seen["target off zero"];
    shortest = std::min(shortest, s.horizon_s);
    longest = std::max(longest, s.horizon_s);
    wu_lo = std::min(wu_lo, s.Wu.minCoeff());
    wu_hi = std::max(wu_hi, s.Wu.maxCoeff());
  }
  const std::map<std::string, double> share = {
      {"motor", 1.0 / 3},   {"pneumatic", 1.0 / 3},        {"hybrid", 1.0 / 3},
      {"hard", 0.6},        {"smooth", 0.4},               {"analytic", 0.9},
      {"mujoco", 0.1},      {"dt 0.005", 0.2},             {"dt 0.01", 0.8},
      {"pressurised start", 0.75}, {"current at start", 0.5}, {"target off zero", 0.7}};
  for (const auto& [category, p] : share) {
    EXPECT_GE(seen[category], p * kCount / 3) << category;
  }
  // Uniform horizons over [0.5, 3] s: 200 draws span nearly all of it.
  EXPECT_LT(shortest, 0.7);
  EXPECT_GT(longest, 2.8);
  // Log-uniform weights over 1e-5 .. 1e-1: 600 draws reach within half a decade of each end.
  EXPECT_LT(wu_lo, 10.0 * 1e-5 / std::sqrt(10.0));
  EXPECT_GT(wu_hi, 1e-1 / std::sqrt(10.0));
}

}  // namespace
}  // namespace has
