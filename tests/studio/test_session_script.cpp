// The session script in-process, with a host that only records what it is asked: lines
// are checked before anything runs (unknown commands and argument counts name the line),
// commands reach the session as the panel's edits would, values the settings refuse stop
// the script, and files that fail to load do not (the error is in the status dump).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/studio/session_script.h"
#include "scenario/scenario_json.h"
#include "studio_test_support.h"

namespace has::studio {
namespace {

using nlohmann::json;
using test::read_text;
using test::settle;
using test::short_case;
using test::TempFolder;
using test::write_text;

struct RecordingHost final : ScriptHost {
  std::vector<std::string> calls;
  void screenshot(const std::string& path) override { calls.push_back("screenshot " + path); }
  void record_start(const std::string& path) override { calls.push_back("record " + path); }
  void record_stop() override { calls.push_back("record stop"); }
  bool show(const std::string& name, bool on) override {
    calls.push_back("show " + name + (on ? " on" : " off"));
    return name == "plots";
  }
  void camera(double, double, double) override { calls.push_back("camera"); }
};

// Runs a script to its end as the headless driver does (blocking on the planners).
void run_script(StudioSession& session, ScriptHost& host, const std::string& text) {
  ScriptRunner runner(parse_script(text, "test.txt"), "test.txt");
  while (runner.tick(session, host) != ScriptRunner::State::kDone) {
    session.wait_for_planners(std::chrono::milliseconds(20));
  }
}

std::string error_of(const std::string& text) {
  try {
    parse_script(text, "s.txt");
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

TEST(SessionScript, LinesAreCheckedBeforeAnythingRuns) {
  const std::string unknown = error_of("# a comment\n\nreplan\nfly away\n");
  EXPECT_TRUE(unknown.starts_with("s.txt:4: unknown command \"fly\"; known: ")) << unknown;
  EXPECT_NE(unknown.find("screenshot"), std::string::npos) << unknown;
  EXPECT_NE(error_of("replan now").find("s.txt:1: \"replan\" takes 0 argument(s), got 1"), std::string::npos);
  EXPECT_NE(error_of("set Wu").find("s.txt:1: \"set\" takes at least 2 argument(s), got 1"), std::string::npos);
  EXPECT_NE(error_of("camera 1 2").find("takes 3 argument(s)"), std::string::npos);
  const auto commands = parse_script("preset case2  # trailing comment\n  run 1.5\n", "s.txt");
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[1].line, 2);
  EXPECT_EQ(commands[1].words, (std::vector<std::string>{"run", "1.5"}));
}

TEST(SessionScript, CommandsEditTheSettingsLikeThePanel) {
  StudioSession s(short_case(1));
  RecordingHost host;
  run_script(s, host,
             "preset case2\n"
             "set Wu 0.1 0.1 1\n"
             "set horizon_s 0.4\n"
             "mask motor\n"
             "mode mpc\n"
             "set replan_every 2\n"
             "param alpha 90\n"
             "set disturbance {\"kind\": \"impulse\", \"time_s\": 0.2, \"torque\": 3}\n"
             "planner escape off\n"
             "planner iterations 40\n"
             "speed 0.5\n"
             "loop off\n"
             "show plots off\n"
             "screenshot a.png\n"
             "quit\n"
             "screenshot never.png\n");
  const Scenario& t = s.settings();
  EXPECT_EQ(t.x0, paper_case(2).x0);
  EXPECT_EQ(t.name, "case2");
  EXPECT_EQ(t.Wu, Control(0.1, 0.1, 1.0));
  EXPECT_EQ(t.horizon_s, 0.4);
  EXPECT_EQ(t.actuators, ActuatorSet::kMotorOnly);
  EXPECT_EQ(t.run.mode, RunMode::kMpc);
  EXPECT_EQ(t.run.replan_every, 2);
  ASSERT_EQ(t.run.plant.size(), 1u);
  EXPECT_EQ(t.run.plant[0], std::make_pair(std::string("alpha"), 90.0));
  EXPECT_EQ(t.run.disturbance.kind, Disturbance::Kind::kImpulse);
  EXPECT_EQ(t.run.disturbance.torque, 3.0);
  EXPECT_FALSE(s.planner_options().escape);
  EXPECT_EQ(s.planner_options().max_iterations, 40);
  EXPECT_EQ(s.speed, 0.5);
  EXPECT_FALSE(s.loop);
  EXPECT_EQ(host.calls, (std::vector<std::string>{"show plots off", "screenshot a.png"})) << "quit stops it";
}

TEST(SessionScript, AValueTheSettingsRefuseStopsTheScriptNamingTheLine) {
  StudioSession s(short_case(1));
  RecordingHost host;
  const Scenario before = s.settings();
  const struct {
    const char* line;
    const char* expected;
  } cases[] = {{"set Wx 1 2", "field \"Wx\""},
               {"set Wu -1 0 0", "field \"Wu\""},
               {"set Wxx 1", "unknown key \"Wxx\""},
               {"mask legs", "field \"actuators\""},
               {"param frobnicate 1", "unknown parameter \"frobnicate\""},
               {"run soon", "\"soon\" is not a number"},
               {"planner escape maybe", "expected on or off"},
               {"show nonsense on", "unknown view element"}};
  for (const auto& c : cases) {
    try {
      run_script(s, host, std::string("replan\n") + c.line + "\n");
      ADD_FAILURE() << c.line << " was accepted";
    } catch (const ScriptError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.starts_with("test.txt:2: ")) << what;
      EXPECT_NE(what.find(c.expected), std::string::npos) << what;
    }
    EXPECT_TRUE(same_scenario(s.settings(), before)) << c.line;
  }
}

TEST(SessionScript, MaskAndWeightChangesShowInTheStatusTotals) {
  TempFolder tmp;
  StudioSession s(short_case(2));
  RecordingHost host;
  run_script(s, host,
             "replan\nstatus " + tmp / "hybrid.json" +
                 "\nmask pneumatic\nreplan\nstatus " + tmp / "pneumatic.json" +
                 "\nmask hybrid\nset Wu 0.1 0.1 1\nreplan\nstatus " + tmp / "heavy_motor.json" + "\n");
  const json hybrid = json::parse(read_text(tmp / "hybrid.json"));
  const json pneumatic = json::parse(read_text(tmp / "pneumatic.json"));
  const json heavy = json::parse(read_text(tmp / "heavy_motor.json"));
  EXPECT_GT(hybrid["plan"]["Um"].get<double>(), 1.0);
  EXPECT_EQ(pneumatic["plan"]["Um"].get<double>(), 0.0);
  EXPECT_GT(pneumatic["plan"]["Ua"].get<double>(), 0.0);
  EXPECT_EQ(pneumatic["plan"]["actuators"], "pneumatic");
  EXPECT_LT(heavy["plan"]["Um"].get<double>(), hybrid["plan"]["Um"].get<double>());
  EXPECT_GT(heavy["plan"]["request_id"].get<int>(), pneumatic["plan"]["request_id"].get<int>());
  EXPECT_EQ(heavy["settings"]["Wu"], json::parse("[0.1, 0.1, 1.0]"));
}

TEST(SessionScript, RunAdvancesSimulatedTimeInLockstep) {
  TempFolder tmp;
  StudioSession s(short_case(1));
  RecordingHost host;
  run_script(s, host, "mode mpc\nrun 0.3\nstatus " + tmp / "a.json" + "\npush 4 0.05\nrun 0.2\n");
  const json a = json::parse(read_text(tmp / "a.json"));
  EXPECT_EQ(a["run"]["step"], 30);
  EXPECT_EQ(a["run"]["mode"], "mpc");
  EXPECT_EQ(a["run"]["mpc"]["replans"], 30) << "lockstep: a re-plan per step, each used";
  EXPECT_EQ(s.sim().step_index(), 50);
  EXPECT_EQ(s.sim().history()[30].disturbance, 4.0);
}

TEST(SessionScript, FilesThatFailToLoadShowTheErrorAndTheScriptGoesOn) {
  TempFolder tmp;
  StudioSession s(short_case(1));
  RecordingHost host;
  write_text(tmp / "bad.json", "{\"dt\": ");
  write_text(tmp / "bad.xml", "<mujoco><worldbody>");
  run_script(s, host,
             "replan\nstatus " + tmp / "before.json" + "\nload " + tmp / "bad.json" + "\nstatus " +
                 tmp / "after_settings.json" + "\nmodel " + tmp / "bad.xml" + "\nstatus " +
                 tmp / "after_model.json" + "\nsave " + tmp / "no/such/folder/s.json" + "\nstatus " +
                 tmp / "after_save.json" + "\n");
  const json before = json::parse(read_text(tmp / "before.json"));
  const json settings = json::parse(read_text(tmp / "after_settings.json"));
  const json model = json::parse(read_text(tmp / "after_model.json"));
  const json save = json::parse(read_text(tmp / "after_save.json"));
  EXPECT_EQ(before["error"], "");
  EXPECT_NE(settings["error"].get<std::string>().find(tmp / "bad.json"), std::string::npos) << settings["error"];
  EXPECT_NE(settings["error"].get<std::string>().find("malformed JSON"), std::string::npos);
  EXPECT_NE(model["error"].get<std::string>().find(tmp / "bad.xml"), std::string::npos) << model["error"];
  EXPECT_NE(save["error"].get<std::string>().find("not saved"), std::string::npos) << save["error"];
  for (const json* after : {&settings, &model, &save}) {
    EXPECT_EQ((*after)["settings"], before["settings"]);
    EXPECT_EQ((*after)["model"], before["model"]);
    EXPECT_EQ((*after)["plan"]["request_id"], before["plan"]["request_id"]);
  }
}

TEST(SessionScript, SaveAndLoadRoundTrip) {
  TempFolder tmp;
  StudioSession s(short_case(1));
  RecordingHost host;
  run_script(s, host,
             "preset case2\nset Wu 0.3 0.01 0.0002\nset x_des 0.1 0 0 0 0\nmode open_loop\nparam ki 1.5\n"
             "save " + tmp / "saved.json" + "\npreset case1\nset Wu 1 1 1\nload " + tmp / "saved.json" +
                 "\nstatus " + tmp / "status.json" + "\n");
  const Scenario saved = load_scenario(tmp / "saved.json");
  EXPECT_TRUE(same_scenario(s.settings(), saved));
  EXPECT_EQ(saved.Wu, Control(0.3, 0.01, 0.0002));
  EXPECT_EQ(saved.x0, paper_case(2).x0);
  const json status = json::parse(read_text(tmp / "status.json"));
  EXPECT_TRUE(same_scenario(parse_scenario(status["settings"].dump(), "status"), saved));
}

}  // namespace
}  // namespace has::studio
