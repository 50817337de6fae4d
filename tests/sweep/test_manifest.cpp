// The manifest and its expansion, in process: counts, values, order, seeds, and the
// refusals (each naming the axis) that must come before any job starts.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "model/ankle_model.h"
#include "scenario/scenario_json.h"
#include "sweep/expand.h"
#include "sweep/manifest.h"

namespace has::sweep {
namespace {

// A short task (20 steps) distinct from the defaults in every value the tests read.
const char* kBase = R"({"x0": [-0.7, 0.3, 0, 0, 0], "horizon_s": 0.2, "dt": 0.01, "Wu": [0.1, 0.2, 0.0003]})";

Manifest manifest(const std::string& body) {
  return parse_manifest(std::string(R"({"base": )") + kBase + ", " + body + "}", "m.json", "");
}

std::string refusal(const std::string& body) {
  try {
    expand_manifest(manifest(body));
  } catch (const ManifestError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SweepRanges, LinearAndLogRangesHitBothEndsExactly) {
  const auto lin = linear_range(0.2, 0.5, 4);
  ASSERT_EQ(lin.size(), 4u);
  EXPECT_EQ(lin.front(), 0.2);
  EXPECT_EQ(lin.back(), 0.5);
  EXPECT_NEAR(lin[1], 0.3, 1e-15);  // one rounding of (to - from) k / (n - 1)
  const auto log = log_range(1.5, 24.0, 5);  // ratio 2 per step
  ASSERT_EQ(log.size(), 5u);
  EXPECT_EQ(log.front(), 1.5);
  EXPECT_EQ(log.back(), 24.0);
  for (int k = 1; k < 4; ++k) EXPECT_NEAR(log[k] / log[k - 1], 2.0, 1e-14);  // a pow and a product
  EXPECT_EQ(linear_range(3.0, 7.0, 1), std::vector<double>{3.0});
}

TEST(SweepRanges, LatinHypercubeHasOnePointPerStratumAndItsSeedFixesIt) {
  const int n = 12;
  const auto a = latin_hypercube_unit(n, 3, 42), b = latin_hypercube_unit(n, 3, 42), c = latin_hypercube_unit(n, 3, 43);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (int d = 0; d < 3; ++d) {
    std::set<int> strata;
    for (int k = 0; k < n; ++k) {
      ASSERT_GE(a[k][d], 0.0);
      ASSERT_LT(a[k][d], 1.0);
      strata.insert(static_cast<int>(a[k][d] * n));
    }
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "dimension " << d;
  }
}

TEST(SweepExpansion, TheGridIsTheFullProductWithTheLastAxisFastest) {
  const Expansion e = expand_manifest(manifest(R"("axes": {
      "Wu[2]": {"values": [0.0002, 0.0005]},
      "horizon_s": {"linear": {"from": 0.1, "to": 0.3, "count": 3}},
      "actuators": {"values": ["hybrid", "motor"]}})"));
  ASSERT_EQ(e.cases.size(), 12u);
  // A vector whose key holds a digit (x0) is an axis too.
  const Expansion start = expand_manifest(manifest(R"("axes": {"x0[0]": {"values": [-0.9, -0.4]}})"));
  ASSERT_EQ(start.cases.size(), 2u);
  EXPECT_EQ(parse_scenario(start.cases[1].scenario_json, "x0").x0[0], -0.4);
  EXPECT_EQ(parse_scenario(start.cases[1].scenario_json, "x0").x0[1], 0.3);
  EXPECT_EQ(e.axis_names, (std::vector<std::string>{"Wu[2]", "horizon_s", "actuators"}));
  EXPECT_FALSE(e.run_jobs);
  EXPECT_EQ(e.cases.front().name, "c0000");
  EXPECT_EQ(e.cases.back().name, "c0011");
  // Case 7 = (1, 0, 1): Wu[2] = 0.0005, horizon 0.1, motor.
  const SweepCase& c = e.cases[7];
  EXPECT_EQ(c.values[0].number, 0.0005);
  EXPECT_EQ(c.values[1].number, 0.1);
  EXPECT_EQ(c.values[2].text, "motor");
  const Scenario s = parse_scenario(c.scenario_json, "case 7");
  EXPECT_EQ(s.Wu[2], 0.0005);
  EXPECT_EQ(s.Wu[1], 0.2);  // the base's other values stay
  EXPECT_EQ(s.horizon_s, 0.1);
  EXPECT_EQ(s.actuators, ActuatorSet::kMotorOnly);
  EXPECT_EQ(s.x0[1], 0.3);
  EXPECT_EQ(s.name, "c0007");
  EXPECT_TRUE(c.model_overrides.empty());
}

TEST(SweepExpansion, HypercubeSamplesCrossTheGridWithinTheirRanges) {
  const Expansion e = expand_manifest(manifest(R"("axes": {"slack": {"values": ["hard", "smooth"]}},
      "latin_hypercube": {"samples": 5, "seed": 9, "axes": {
        "alpha": {"from": 70, "to": 130}, "plant.Lp": {"from": 0.7, "to": 1.3, "log": true}}})"));
  ASSERT_EQ(e.cases.size(), 10u);
  EXPECT_EQ(e.axis_names, (std::vector<std::string>{"slack", "alpha", "plant.Lp"}));
  EXPECT_TRUE(e.run_jobs);  // plant.Lp is a mismatch of the simulated plant: record runs
  std::set<int> alpha_strata;
  for (std::size_t k = 0; k < 5; ++k) {
    const SweepCase& hard = e.cases[k];
    const SweepCase& smooth = e.cases[5 + k];  // the same sample under the other grid value
    EXPECT_EQ(hard.values[1].number, smooth.values[1].number);
    const double alpha = hard.values[1].number, lp = hard.values[2].number;
    EXPECT_GE(alpha, 70.0);
    EXPECT_LT(alpha, 130.0);
    EXPECT_GE(lp, 0.7);
    EXPECT_LT(lp, 1.3);
    alpha_strata.insert(static_cast<int>((alpha - 70.0) / 60.0 * 5));
    ASSERT_EQ(hard.model_overrides.size(), 1u);
    EXPECT_EQ(hard.model_overrides[0].first, "alpha");
    const Scenario s = parse_scenario(hard.scenario_json, "case");
    ASSERT_EQ(s.run.plant.size(), 1u);
    EXPECT_EQ(s.run.plant[0].first, "Lp");
    EXPECT_EQ(s.run.plant[0].second, lp);
  }
  EXPECT_EQ(alpha_strata.size(), 5u);
  const Expansion again = expand_manifest(manifest(R"("axes": {"slack": {"values": ["hard", "smooth"]}},
      "latin_hypercube": {"samples": 5, "seed": 9, "axes": {
        "alpha": {"from": 70, "to": 130}, "plant.Lp": {"from": 0.7, "to": 1.3, "log": true}}})"));
  for (std::size_t k = 0; k < 10; ++k) EXPECT_EQ(again.cases[k].scenario_json, e.cases[k].scenario_json);
}

TEST(SweepManifestErrors, AnUnknownAxisIsRefusedByName) {
  const std::string why = refusal(R"("axes": {"dt": {"values": [0.01]}, "kii": {"values": [1, 2]}})");
  EXPECT_NE(why.find("m.json: axis \"kii\": unknown"), std::string::npos) << why;
  EXPECT_NE(refusal(R"("axes": {"Wu[3]": {"values": [1]}})").find("axis \"Wu[3]\""), std::string::npos);
  // Vector elements are parsed by hand (sweep/expand.cpp): the index past the end, one of
  // twenty digits, an index that is not a number and a key that is no identifier.
  EXPECT_NE(refusal(R"("axes": {"Wu[3]": {"values": [1]}})").find("index 3 outside"), std::string::npos);
  EXPECT_NE(refusal(R"("axes": {"x0[12345678901234567890]": {"values": [1]}})").find("outside \"x0\""),
            std::string::npos);
  EXPECT_NE(refusal(R"("axes": {"Wu[a]": {"values": [1]}})").find("axis \"Wu[a]\""), std::string::npos);
  EXPECT_NE(refusal(R"("axes": {"2u[0]": {"values": [1]}})").find("axis \"2u[0]\""), std::string::npos);
  EXPECT_NE(refusal(R"("axes": {"plant.speed": {"values": [1]}})").find("axis \"plant.speed\""), std::string::npos);
  EXPECT_NE(refusal(R"("axes": {"name": {"values": ["a"]}})").find("axis \"name\""), std::string::npos);
}

TEST(SweepManifestErrors, EmptyRangesAreRefusedByName) {
  EXPECT_NE(refusal(R"("axes": {"ki": {"values": []}})").find("axis \"ki\": an empty list"), std::string::npos);
  EXPECT_NE(refusal(R"("axes": {"ki": {"linear": {"from": 1, "to": 3, "count": 0}}})").find("axis \"ki\" linear count: an empty range"),
            std::string::npos);
  EXPECT_NE(refusal(R"("axes": {"ki": {"log": {"from": 2, "to": 2, "count": 4}}})").find("axis \"ki\" log: an empty range"),
            std::string::npos);
  EXPECT_NE(refusal(R"("latin_hypercube": {"samples": 4, "seed": 1, "axes": {"alpha": {"from": 90, "to": 80}}})")
                .find("latin_hypercube axis \"alpha\": an empty range"),
            std::string::npos);
  EXPECT_NE(refusal(R"("axes": {})").find("no axes"), std::string::npos);
}

TEST(SweepManifestErrors, AValueTheScenarioOrTheModelRefusesIsRefusedWithItsAxis) {
  // dt beyond 2 Lm / Rm = 0.02 of the paper's motor (app/planning.h).
  std::string why = refusal(R"("axes": {"dt": {"values": [0.01, 0.05]}})");
  EXPECT_NE(why.find("axis \"dt\" value 0.05:"), std::string::npos) << why;
  why = refusal(R"("axes": {"actuators": {"values": ["hybrid", "jet"]}})");
  EXPECT_NE(why.find("axis \"actuators\" value \"jet\": field \"actuators\""), std::string::npos) << why;
  why = refusal(R"("axes": {"alpha": {"values": [100, -3]}})");
  EXPECT_NE(why.find("axis \"alpha\" value -3: parameter alpha must be positive"), std::string::npos) << why;
  // Each value alone is fine; together the horizon is no whole multiple of dt.
  why = refusal(R"("axes": {"dt": {"values": [0.01, 0.004]}, "horizon_s": {"values": [0.2, 0.25]}})");
  EXPECT_NE(why.find("case c0003 (dt = 0.004, horizon_s = 0.25): field \"horizon_s\""), std::string::npos) << why;
}

TEST(SweepManifestErrors, UnknownKeysAndBadKindsAreRefused) {
  EXPECT_THROW(parse_manifest(std::string(R"({"base": )") + kBase + R"(, "axis": {}})", "m.json", ""), ManifestError);
  EXPECT_THROW(manifest(R"("axes": {"ki": {"range": [1, 2]}})"), ManifestError);
  EXPECT_THROW(manifest(R"("axes": {"ki": {"values": [1]}}, "plan": {"budget_s": 0}})"), ManifestError);
  EXPECT_THROW(parse_manifest(R"({"base": "no/such/file.json", "axes": {"ki": {"values": [1]}}})", "m.json", ""),
               ManifestError);
}

}  // namespace
}  // namespace has::sweep
