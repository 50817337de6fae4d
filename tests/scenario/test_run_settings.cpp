// The run settings of a scenario file: run mode, duration, disturbance, the simulated
// plant's overrides, picture size and rate; each read, checked and round-tripped.
#include <gtest/gtest.h>

#include "scenario/scenario_json.h"

namespace has {
namespace {

std::string parse_error(const std::string& text) {
  try {
    parse_scenario(text, "run.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RunSettings, EveryFieldIsRead) {
  const Scenario s = parse_scenario(R"({
    "run_mode": "mpc", "duration_s": 3.5, "replan_every": 4,
    "disturbance": {"kind": "impulse", "time_s": 0.5, "torque": -5, "duration_s": 0.05},
    "plant": {"alpha": 80, "Lp": 1.2}, "width": 800, "height": 600, "fps": 25, "time_s": 0.7
  })", "run.json");
  EXPECT_EQ(s.run.mode, RunMode::kMpc);
  EXPECT_EQ(s.run.duration_s, 3.5);
  EXPECT_EQ(s.run.replan_every, 4);
  EXPECT_EQ(s.run.disturbance.kind, Disturbance::Kind::kImpulse);
  EXPECT_EQ(s.run.disturbance.time_s, 0.5);
  EXPECT_EQ(s.run.disturbance.torque, -5.0);
  EXPECT_EQ(s.run.disturbance.duration_s, 0.05);
  ASSERT_EQ(s.run.plant.size(), 2u);
  EXPECT_EQ(s.run.width, 800);
  EXPECT_EQ(s.run.height, 600);
  EXPECT_EQ(s.run.fps, 25.0);
  EXPECT_EQ(s.run.time_s, 0.7);
  const PlantParameters sim = simulated_plant(paper_parameters(), s.run);
  EXPECT_EQ(sim.alpha, 80.0);
  EXPECT_EQ(sim.Lp, 1.2);
  EXPECT_EQ(sim.Rp, paper_parameters().Rp);
}

TEST(RunSettings, RoundTripExactly) {
  Scenario s = paper_case(2);
  s.run.mode = RunMode::kOpenLoop;
  s.run.disturbance = {Disturbance::Kind::kStep, 1.0 / 3.0, 0.1, 0.02};
  s.run.plant = {{"ki", 2.5}, {"mu", 0.0015}};
  s.run.fps = 29.97;
  const Scenario back = parse_scenario(scenario_to_json(s), "round trip");
  EXPECT_TRUE(same_scenario(s, back));
  ASSERT_EQ(back.run.plant.size(), 2u);
  Scenario other = back;
  other.run.plant[1].second = 0.0016;
  EXPECT_FALSE(same_scenario(s, other));
}

TEST(RunSettings, BadValuesNameTheirField) {
  EXPECT_NE(parse_error(R"({"run_mode": "closed"})").find(R"(field "run_mode": unknown value "closed")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"duration_s": -1})").find(R"(field "duration_s")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"replan_every": 0})").find(R"(field "replan_every")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"replan_every": 1.5})").find("whole number"), std::string::npos);
  EXPECT_NE(parse_error(R"({"disturbance": {"kind": "shove"}})").find(R"(field "disturbance")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"disturbance": {"torq": 1}})").find(R"(unknown key "torq")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"disturbance": {"kind": "impulse", "duration_s": 0}})").find("duration_s must be in (0, 3600] s"), std::string::npos);
  EXPECT_NE(parse_error(R"({"plant": {"alpah": 80}})").find(R"(unknown parameter "alpah")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"plant": {"Lp": -1}})").find("Lp must be positive"), std::string::npos);
  EXPECT_NE(parse_error(R"({"plant": [1]})").find(R"(field "plant")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"width": 641})").find(R"(field "width": must be even)"), std::string::npos);
  EXPECT_NE(parse_error(R"({"height": 4000})").find(R"(field "height")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"fps": 0})").find(R"(field "fps")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"time_s": -0.5})").find(R"(field "time_s")"), std::string::npos);
}

// What was accepted before the physical ranges (issue 9): each refused, naming the
// field and the range. A wrapped integer (get<int> of 4294967296640 is 640) and a
// 5e-324 frame rate passed the old checks.
TEST(RunSettings, ValuesOutsideTheirPhysicalRangeAreRefused) {
  const std::pair<const char*, const char*> refusals[] = {
      {R"({"width": 4294967296640})", R"(field "width": the whole number 4294967296640 is out of range)"},
      {R"({"height": -4294966816})", R"(field "height": the whole number -4294966816 is out of range)"},
      {R"({"replan_every": 4294967297})", R"(field "replan_every": the whole number 4294967297 is out of range)"},
      {R"({"replan_every": -4294967297})", R"(field "replan_every": the whole number -4294967297 is out of range)"},
      {R"({"replan_every": 18446744073709551615})", "is out of range"},
      {R"({"replan_every": 100001})", R"(field "replan_every": must be in [1, 100000])"},
      {R"({"width": 640.0})", "expected a whole number, got a number with a fraction or exponent"},
      {R"({"fps": 5e-324})", R"(field "fps": must be in [1, 240] frames per second)"},
      {R"({"fps": 0.99})", R"(field "fps": must be in [1, 240])"},
      {R"({"time_s": 1e7})", R"(field "time_s": must be in [0, duration_s])"},
      {R"({"time_s": 1e300, "duration_s": 3600})", R"(field "time_s")"},
      {R"({"time_s": 2.5, "duration_s": 2})", R"(field "time_s": must be in [0, duration_s])"},
      {R"({"duration_s": 3600.5})", R"(field "duration_s": must be in (0, 3600])"},
      {R"({"disturbance": {"kind": "impulse", "time_s": -0.1}})", R"(field "disturbance": time_s must be in [0, 3600] s)"},
      {R"({"disturbance": {"kind": "step", "time_s": -1e-300}})", "time_s must be in [0, 3600] s"},
      {R"({"disturbance": {"kind": "step", "time_s": 4000}})", "time_s must be in [0, 3600] s"},
      {R"({"plant": {"Rm": -1}})", R"(field "plant": parameter Rm must be positive)"},
      {R"({"plant": {"Rp": -0.5}})", "parameter Rp must be positive"},
      {R"({"plant": {"alpha": -100}})", "parameter alpha must be positive"},
      {R"({"plant": {"ki": 0}})", "parameter ki must not be zero"},
  };
  for (const auto& [json, expected] : refusals) {
    const std::string message = parse_error(json);
    EXPECT_NE(message.find(expected), std::string::npos) << json << " gave: " << message;
  }
}

}  // namespace
}  // namespace has
