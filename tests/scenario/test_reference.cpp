// The scenario's tracking fields: the "reference" object (constant, sine, chirp, csv)
// and "Wx_run", read strictly (unknown and foreign keys refused by name), checked
// against their physical ranges, saved and read back, and the reference's omega
// consistent with its theta.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <unistd.h>

#include "scenario/reference.h"
#include "scenario/scenario_json.h"

namespace has {
namespace {

namespace fs = std::filesystem;

std::string with_reference(const std::string& reference, const std::string& Wx_run = "[50, 0.5, 0, 0, 0]") {
  return R"({"x0": [0, 0, 0, 0, 0], "horizon_s": 1.0, "dt": 0.01, "Wx_run": )" + Wx_run +
         R"(, "reference": )" + reference + "}";
}

// A scenario parse that must fail; returns the message.
std::string refusal(const std::string& text) {
  try {
    parse_scenario(text, "test.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return {};
}

class CsvFile {
 public:
  explicit CsvFile(const std::string& text) {
    path_ = (fs::temp_directory_path() / ("has_reference_" + std::to_string(::getpid()) + "_" +
                                          std::to_string(counter_++) + ".csv")).string();
    std::ofstream(path_) << text;
  }
  ~CsvFile() { fs::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::string path_;
};

TEST(ScenarioReference, AnOldFileIsPointToPoint) {
  const Scenario s = parse_scenario(R"({"x0": [-0.7, 0, 0, 0, 0]})", "old.json");
  EXPECT_EQ(s.reference.kind, ReferenceKind::kConstant);
  EXPECT_TRUE((s.Wx_run.array() == 0.0).all());
  EXPECT_FALSE(is_tracking(s));
  EXPECT_TRUE(reference_states(s.reference, s.x_des, s.dt, s.horizon_steps()).empty());
}

TEST(ScenarioReference, SineIsReadAndFollowsItsFormula) {
  const Scenario s = parse_scenario(
      with_reference(R"({"kind": "sine", "amplitude": 0.3, "frequency_hz": 1.5, "offset": -0.4})"), "t.json");
  ASSERT_EQ(s.reference.kind, ReferenceKind::kSine);
  EXPECT_TRUE(is_tracking(s));
  const std::vector<State> r = reference_states(s.reference, s.x_des, s.dt, s.horizon_steps());
  ASSERT_EQ(r.size(), 101u);
  const double w = 2.0 * std::numbers::pi * 1.5;
  EXPECT_DOUBLE_EQ(r[17][kTheta], -0.4 + 0.3 * std::sin(w * 0.17));
  EXPECT_DOUBLE_EQ(r[17][kOmega], 0.3 * w * std::cos(w * 0.17));
}

// omega is d theta / dt: a centred difference of theta (h = 1e-6 s, error O(h^2 theta''')
// ~ 1e-10 here) agrees with the analytic omega of sine and chirp.
TEST(ScenarioReference, OmegaIsTheDerivativeOfThetaForSineAndChirp) {
  Reference sine;
  sine.kind = ReferenceKind::kSine;
  sine.amplitude = 0.35;
  sine.frequency_hz = 2.3;
  sine.offset = 0.1;
  Reference chirp;
  chirp.kind = ReferenceKind::kChirp;
  chirp.amplitude = 0.25;
  chirp.f0_hz = 0.2;
  chirp.f1_hz = 5.0;
  const State x_des = State::Zero();
  const double T = 1.5, h = 1e-6;
  for (const Reference& r : {sine, chirp}) {
    for (double t : {0.05, 0.4, 0.77, 1.3}) {
      const double fd = (reference_at(r, t + h, T, x_des).theta - reference_at(r, t - h, T, x_des).theta) / (2 * h);
      EXPECT_NEAR(reference_at(r, t, T, x_des).omega, fd, 1e-6) << to_string(r.kind) << " t " << t;
    }
  }
  // The chirp's instantaneous frequency reaches f1 at the end of the horizon: its phase
  // rate there is 2 pi f1.
  const double end_rate = (reference_at(chirp, T, T, x_des).omega) /
                          (chirp.amplitude * std::cos(2 * std::numbers::pi * (0.2 * T + 0.5 * (5.0 - 0.2) * T)));
  EXPECT_NEAR(end_rate, 2 * std::numbers::pi * 5.0, 1e-9);
}

TEST(ScenarioReference, CsvWithoutOmegaTakesTheDifferencesOfTheta) {
  // theta = 0.2 t^2: central differences are exact for a parabola, one-sided ones at
  // the ends are off by 0.2 h.
  CsvFile csv("t,theta\n0,0\n0.5,0.05\n1.0,0.2\n1.5,0.45\n");
  const Scenario s = parse_scenario(with_reference(R"({"kind": "csv", "path": ")" + csv.path() + R"("})"), "t.json");
  ASSERT_TRUE(s.reference.samples);
  const ReferenceSamples& r = *s.reference.samples;
  EXPECT_FALSE(r.omega_given);
  EXPECT_NEAR(r.omega[1], 0.4 * 0.5, 1e-15);
  EXPECT_NEAR(r.omega[2], 0.4 * 1.0, 1e-15);
  EXPECT_NEAR(r.omega[0], 0.1, 1e-15);  // (0.05 - 0) / 0.5
  // Linear between the samples.
  EXPECT_NEAR(reference_at(s.reference, 0.75, 1.0, s.x_des).theta, 0.125, 1e-15);
}

TEST(ScenarioReference, CsvOmegaColumnIsUsedAsGiven) {
  CsvFile csv("t,theta,omega\n0,0.1,0.7\n2,0.3,-0.9\n");
  const Scenario s = parse_scenario(with_reference(R"({"kind": "csv", "path": ")" + csv.path() + R"("})"), "t.json");
  EXPECT_TRUE(s.reference.samples->omega_given);
  EXPECT_NEAR(reference_at(s.reference, 1.0, 1.0, s.x_des).omega, -0.1, 1e-15);
}

TEST(ScenarioReference, SavedAndReadBackUnchanged) {
  const Scenario s = parse_scenario(
      with_reference(R"({"kind": "chirp", "amplitude": 0.2, "f0_hz": 0.3, "f1_hz": 4.5})"), "t.json");
  const fs::path file = fs::temp_directory_path() / ("has_reference_roundtrip_" + std::to_string(::getpid()) + ".json");
  save_scenario(s, file.string());
  const Scenario back = load_scenario(file.string());
  fs::remove(file);
  EXPECT_TRUE(same_scenario(s, back));
  EXPECT_EQ(back.reference.kind, ReferenceKind::kChirp);
  EXPECT_EQ(back.Wx_run, s.Wx_run);
}

TEST(ScenarioReference, UnknownOrForeignKeysAreRefusedByName) {
  EXPECT_NE(refusal(with_reference(R"({"kind": "sine", "amplitude": 0.3, "frequency_hz": 1, "phase": 2})"))
                .find(R"(field "reference": key "phase" is not one of kind "sine")"),
            std::string::npos);
  // A chirp's key on a sine is inconsistent, not silently ignored.
  EXPECT_NE(refusal(with_reference(R"({"kind": "sine", "amplitude": 0.3, "frequency_hz": 1, "f0_hz": 2})"))
                .find(R"(key "f0_hz" is not one of kind "sine")"),
            std::string::npos);
  EXPECT_NE(refusal(with_reference(R"({"kind": "constant", "amplitude": 0.3})")).find(R"(key "amplitude")"),
            std::string::npos);
  EXPECT_NE(refusal(with_reference(R"({"kind": "chirp", "amplitude": 0.3, "f0_hz": 1})"))
                .find(R"(kind "chirp" needs "f1_hz")"),
            std::string::npos);
  EXPECT_NE(refusal(with_reference(R"({"amplitude": 0.3})")).find(R"(field "reference": "kind" is missing)"),
            std::string::npos);
  EXPECT_NE(refusal(with_reference(R"({"kind": "square"})")).find(R"("kind": unknown value "square")"),
            std::string::npos);
  EXPECT_NE(refusal(with_reference(R"({"kind": "sine", "amplitude": "big", "frequency_hz": 1})"))
                .find(R"("amplitude": expected a number)"),
            std::string::npos);
  EXPECT_NE(refusal(with_reference(R"({"kind": "constant"})", "[1, 2, 3]")).find(R"(field "Wx_run")"),
            std::string::npos);
}

TEST(ScenarioReference, PhysicalRangesAreChecked) {
  // Nyquist of dt = 0.01 is 50 Hz.
  EXPECT_NE(refusal(with_reference(R"({"kind": "sine", "amplitude": 0.01, "frequency_hz": 60})"))
                .find(R"("frequency_hz" is 60, outside [0, 50])"),
            std::string::npos);
  EXPECT_NE(refusal(with_reference(R"({"kind": "sine", "amplitude": 2, "frequency_hz": 1, "offset": 1.5})"))
                .find("|offset| + amplitude is 3.5"),
            std::string::npos);
  // 0.5 rad at 40 Hz is 126 rad/s.
  EXPECT_NE(refusal(with_reference(R"({"kind": "chirp", "amplitude": 0.5, "f0_hz": 1, "f1_hz": 40})"))
                .find("beyond the 100 rad/s"),
            std::string::npos);
  EXPECT_NE(refusal(with_reference(R"({"kind": "sine", "amplitude": 0.1, "frequency_hz": 1})",
                                   "[1, -2, 0, 0, 0]"))
                .find(R"(field "Wx_run": weights must be >= 0)"),
            std::string::npos);
}

TEST(ScenarioReference, BadCsvFilesAreRefusedNamingTheProblem) {
  const auto csv_refusal = [](const std::string& text) {
    CsvFile csv(text);
    return refusal(with_reference(R"({"kind": "csv", "path": ")" + csv.path() + R"("})"));
  };
  EXPECT_NE(csv_refusal("time,angle\n0,0\n1,1\n").find("line 1: the header is \"time,angle\""), std::string::npos);
  EXPECT_NE(csv_refusal("t,theta\n0,0\n0.5,x\n2,1\n").find("line 3: column theta is \"x\""), std::string::npos);
  EXPECT_NE(csv_refusal("t,theta\n0,0\n0.5,0.1\n0.5,0.2\n2,1\n").find("line 4: t = 0.5 does not increase"),
            std::string::npos);
  EXPECT_NE(csv_refusal("t,theta\n0,0\n0.5,0.1,3\n").find("line 3: 3 columns"), std::string::npos);
  // The horizon is 1 s; the file ends at 0.8 s.
  EXPECT_NE(csv_refusal("t,theta\n0,0\n0.8,0.1\n").find("not the whole horizon [0, 1] s"), std::string::npos);
  EXPECT_NE(csv_refusal("t,theta\n0,0\n2,4\n").find("theta at t = 2 is 4, outside [-pi, pi]"), std::string::npos);
  EXPECT_NE(refusal(with_reference(R"({"kind": "csv", "path": "/nonexistent/ref.csv"})"))
                .find(R"(field "reference": "path": /nonexistent/ref.csv: cannot open)"),
            std::string::npos);
  // A device that never ends is refused before it is read.
  EXPECT_NE(refusal(with_reference(R"({"kind": "csv", "path": "/dev/zero"})")).find("not a regular file"),
            std::string::npos);
}

// The shipped gait profile is a valid reference over its one stride, inside the
// joint's range, and its own README's numbers (peak plantarflexion about -17.7 deg,
// peak dorsiflexion 10 deg) hold.
TEST(ScenarioReference, TheShippedGaitProfileCoversOneStride) {
  const ReferenceSamples gait = read_reference_samples(std::string(HAS_ASSET_DIR) + "/gait/ankle_gait.csv");
  EXPECT_EQ(gait.t.size(), 101u);
  EXPECT_DOUBLE_EQ(gait.t.front(), 0.0);
  EXPECT_NEAR(gait.t.back(), 1.1, 1e-12);
  const auto [lo, hi] = std::minmax_element(gait.theta.begin(), gait.theta.end());
  EXPECT_NEAR(*lo * 180 / std::numbers::pi, -17.7, 0.1);
  EXPECT_NEAR(*hi * 180 / std::numbers::pi, 10.0, 0.1);
  EXPECT_NEAR(gait.theta.front(), gait.theta.back(), 1e-12);  // periodic over the stride
}

}  // namespace
}  // namespace has
