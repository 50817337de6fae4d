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
  EXPECT_NE(parse_error(R"({"disturbance": {"kind": "impulse", "duration_s": 0}})").find("duration_s must be > 0"), std::string::npos);
  EXPECT_NE(parse_error(R"({"plant": {"alpah": 80}})").find(R"(unknown parameter "alpah")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"plant": {"Lp": -1}})").find("Lp must be positive"), std::string::npos);
  EXPECT_NE(parse_error(R"({"plant": [1]})").find(R"(field "plant")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"width": 641})").find(R"(field "width": must be even)"), std::string::npos);
  EXPECT_NE(parse_error(R"({"height": 4000})").find(R"(field "height")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"fps": 0})").find(R"(field "fps")"), std::string::npos);
  EXPECT_NE(parse_error(R"({"time_s": -0.5})").find(R"(field "time_s")"), std::string::npos);
}

}  // namespace
}  // namespace has
