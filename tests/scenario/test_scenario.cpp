// The scenario file: the paper's defaults, every field read, every refusal naming its
// field, exact round trips of awkward doubles, atomic saves and the shipped examples.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "scenario/scenario_json.h"

namespace has {
namespace {

namespace fs = std::filesystem;

// The message of the ScenarioError that parsing `text` as "case.json" throws.
std::string parse_error(const std::string& text) {
  try {
    parse_scenario(text, "case.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

Scenario parse(const std::string& text) { return parse_scenario(text, "case.json"); }

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ScenarioDefaults, AnEmptyObjectIsThePaperCase1) {
  const Scenario s = parse("{}");
  EXPECT_EQ(s.name, "");
  EXPECT_EQ(s.model, "");
  EXPECT_EQ(s.x0, (State() << -0.7, 0.0, 0.0, 0.0, 0.0).finished());
  EXPECT_EQ(s.x_des, State::Zero());
  EXPECT_EQ(s.Wx, (State() << 100.0, 20.0, 0.0, 0.0, 0.0).finished());
  EXPECT_EQ(s.Wu, kDefaultWu);
  EXPECT_EQ(s.horizon_s, 1.5);
  EXPECT_EQ(s.dt, 0.01);
  EXPECT_EQ(s.horizon_steps(), 150);
  EXPECT_EQ(s.actuators, ActuatorSet::kHybrid);
  EXPECT_EQ(s.slack, SlackLaw::kHard);
  EXPECT_EQ(s.backend, Backend::kAnalytic);
  EXPECT_EQ(s.scheme, DiscreteScheme::kExplicitEuler);
  EXPECT_TRUE(same_scenario(s, Scenario{}));
}

TEST(ScenarioDefaults, PaperCasesDifferFromTheDefaultsInX0AndName) {
  Scenario expected;
  expected.name = "case1";
  EXPECT_TRUE(same_scenario(paper_case(1), expected));
  expected.name = "case2";
  expected.x0 = (State() << -1.0, 1.7, 0.0, 0.0, 0.0).finished();
  EXPECT_TRUE(same_scenario(paper_case(2), expected));
  EXPECT_THROW(paper_case(3), std::invalid_argument);
}

TEST(ScenarioDefaults, HorizonStepsRoundsTheRatio) {
  Scenario s;
  s.horizon_s = 0.3;  // 0.3 / 0.1 is 2.9999999999999996 in doubles
  s.dt = 0.1;
  EXPECT_EQ(s.horizon_steps(), 3);
  EXPECT_EQ(check_scenario(s), "");
}

TEST(ScenarioParse, EveryFieldIsRead) {
  const Scenario s = parse(R"({
    "name": "sweep", "model": "/tmp/other ankle.xml",
    "x0": [0.1, -0.2, 0.3, 0.4, -0.5], "x_des": [1, 2, 3, 4, 5],
    "Wx": [1, 2, 3, 4, 5], "Wu": [0.5, 0.25, 0.125],
    "horizon_s": 2, "dt": 0.02,
    "actuators": "pneumatic", "slack": "smooth", "backend": "mujoco", "scheme": "mujoco"})");
  EXPECT_EQ(s.name, "sweep");
  EXPECT_EQ(s.model, "/tmp/other ankle.xml");
  EXPECT_EQ(s.x0, (State() << 0.1, -0.2, 0.3, 0.4, -0.5).finished());
  EXPECT_EQ(s.x_des, (State() << 1, 2, 3, 4, 5).finished());
  EXPECT_EQ(s.Wx, (State() << 1, 2, 3, 4, 5).finished());
  EXPECT_EQ(s.Wu, Control(0.5, 0.25, 0.125));
  EXPECT_EQ(s.horizon_s, 2.0);
  EXPECT_EQ(s.dt, 0.02);
  EXPECT_EQ(s.horizon_steps(), 100);
  EXPECT_EQ(s.actuators, ActuatorSet::kPneumaticOnly);
  EXPECT_EQ(s.slack, SlackLaw::kSmooth);
  EXPECT_EQ(s.backend, Backend::kMujoco);
  EXPECT_EQ(s.scheme, DiscreteScheme::kMujocoEuler);
}

TEST(ScenarioParse, EveryEnumNameIsRead) {
  EXPECT_EQ(parse(R"({"actuators": "hybrid"})").actuators, ActuatorSet::kHybrid);
  EXPECT_EQ(parse(R"({"actuators": "motor"})").actuators, ActuatorSet::kMotorOnly);
  EXPECT_EQ(parse(R"({"actuators": "pneumatic"})").actuators, ActuatorSet::kPneumaticOnly);
  EXPECT_EQ(parse(R"({"slack": "hard"})").slack, SlackLaw::kHard);
  EXPECT_EQ(parse(R"({"slack": "smooth"})").slack, SlackLaw::kSmooth);
  EXPECT_EQ(parse(R"({"backend": "analytic"})").backend, Backend::kAnalytic);
  EXPECT_EQ(parse(R"({"scheme": "euler"})").scheme, DiscreteScheme::kExplicitEuler);
  EXPECT_EQ(parse(R"({"scheme": "mujoco"})").scheme, DiscreteScheme::kMujocoEuler);
}

TEST(ScenarioParse, TheMujocoBackendDefaultsToTheMujocoScheme) {
  const Scenario s = parse(R"({"backend": "mujoco"})");
  EXPECT_EQ(s.backend, Backend::kMujoco);
  EXPECT_EQ(s.scheme, DiscreteScheme::kMujocoEuler);
}

// The range ends themselves are physical settings, accepted: the longest horizon at
// the finest step (1e5 steps), one step of the coarsest dt, the angle limits.
TEST(ScenarioParse, TheEndsOfEveryRangeAreAccepted) {
  EXPECT_EQ(parse(R"({"horizon_s": 10, "dt": 0.0001})").horizon_steps(), 100000);
  EXPECT_EQ(parse(R"({"horizon_s": 0.1, "dt": 0.1})").horizon_steps(), 1);
  const Scenario s = parse(R"({"x0": [3.141592653589793, -100, 0, 0, 0],
                               "x_des": [-3.141592653589793, 100, 0, 0, 0],
                               "fps": 1, "duration_s": 3600, "time_s": 3600,
                               "replan_every": 100000, "disturbance": {"time_s": 3600}})");
  EXPECT_EQ(s.run.replan_every, 100000);
  EXPECT_EQ(parse(R"({"Wu": [0, 0, 1e-9], "actuators": "motor"})").actuators, ActuatorSet::kMotorOnly);
  EXPECT_EQ(parse(R"({"Wu": [0, 1e-9, 0], "actuators": "pneumatic"})").actuators,
            ActuatorSet::kPneumaticOnly);
  EXPECT_EQ(parse("{\"name\": \"" + std::string(256, 'n') + "\"}").name.size(), 256u);
}

// A file just over 1 MiB is refused by its size before it is parsed (a 50 MB name
// took 20 s and 325 MB); the message names the file.
TEST(ScenarioParse, AFileOverOneMebibyteIsRefusedUnparsed) {
  const std::string big = "{\"name\": \"" + std::string(kMaxScenarioFileBytes, 'n') + "\"}";
  const std::string message = parse_error(big);
  EXPECT_NE(message.find("larger than 1048576 bytes"), std::string::npos) << message;
}

// A refusal of one field's value: the message must name the source and the field.
struct Refusal {
  const char* label;
  const char* json;
  const char* field;
  const char* detail;  // a part of the message that says what is wrong
};

void PrintTo(const Refusal& r, std::ostream* out) { *out << r.json; }

class ScenarioRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(ScenarioRefusal, NamesTheSourceAndTheField) {
  const std::string message = parse_error(GetParam().json);
  EXPECT_EQ(message.rfind("case.json: ", 0), 0u) << message;
  EXPECT_NE(message.find(std::string("field \"") + GetParam().field + "\""), std::string::npos)
      << message;
  EXPECT_NE(message.find(GetParam().detail), std::string::npos) << message;
}

const Refusal kRefusals[] = {
    {"NameNotString", R"({"name": 3})", "name", "expected a string, got number"},
    {"ModelNotString", R"({"model": ["a.xml"]})", "model", "expected a string, got array"},
    {"DtString", R"({"dt": "0.01"})", "dt", "expected a number, got string"},
    {"HorizonBoolean", R"({"horizon_s": true})", "horizon_s", "expected a number, got boolean"},
    {"DtNull", R"({"dt": null})", "dt", "expected a number, got null"},
    {"X0NotArray", R"({"x0": -0.7})", "x0", "expected an array of 5 numbers, got number"},
    {"X0Object", R"({"x0": {}})", "x0", "expected an array of 5 numbers, got object"},
    {"WxTooShort", R"({"Wx": [100, 20, 0, 0]})", "Wx", "expected an array of 5 numbers, got 4"},
    {"XDesTooLong", R"({"x_des": [0, 0, 0, 0, 0, 0]})", "x_des", "got 6"},
    {"WuTooLong", R"({"Wu": [0.1, 0.1, 0.1, 0.1, 0.1]})", "Wu",
     "expected an array of 3 numbers, got 5"},
    {"WuEmpty", R"({"Wu": []})", "Wu", "got 0"},
    {"X0StringElement", R"({"x0": [0, 0, "0", 0, 0]})", "x0", "string at index 2"},
    {"WuNestedArray", R"({"Wu": [[0.1], 0.1, 0.1]})", "Wu", "array at index 0"},
    {"WxNegative", R"({"Wx": [100, -20, 0, 0, 0]})", "Wx", "weights must be >= 0, element 1"},
    {"WuNegative", R"({"Wu": [0.1, 0.1, -1e-4]})", "Wu", "weights must be >= 0, element 2"},
    {"HorizonZero", R"({"horizon_s": 0})", "horizon_s", "must be in [dt, 10] s"},
    {"HorizonNegative", R"({"horizon_s": -1.5})", "horizon_s", "must be in [dt, 10] s"},
    {"DtZero", R"({"dt": 0})", "dt", "must be in [0.0001, 0.1] s"},
    {"DtNegative", R"({"dt": -0.01})", "dt", "must be in [0.0001, 0.1] s"},
    {"DtHuge", R"({"dt": 1e6, "horizon_s": 1e6})", "dt", "must be in [0.0001, 0.1] s, got 1e+06"},
    {"DtTiny", R"({"dt": 1e-300, "horizon_s": 1e-300})", "dt", "got 1e-300"},
    {"DtJustBelow", R"({"dt": 0.0000999, "horizon_s": 0.0999})", "dt", "must be in [0.0001, 0.1]"},
    {"HorizonNotMultiple", R"({"horizon_s": 1.505})", "horizon_s", "not a whole multiple of dt"},
    {"HorizonBelowOneStep", R"({"horizon_s": 0.004})", "horizon_s", "must be in [dt, 10] s = [0.01, 10]"},
    {"HorizonOverTen", R"({"horizon_s": 10.01, "dt": 0.01})", "horizon_s", "must be in [dt, 10] s"},
    {"HorizonHuge", R"({"horizon_s": 1e6})", "horizon_s", "got 1e+06"},
    {"ThetaOverPi", R"({"x0": [3.1416, 0, 0, 0, 0]})", "x0", "angle theta = 3.1416 rad is outside [-pi, pi]"},
    {"ThetaHuge", R"({"x0": [1e300, 0, 0, 0, 0]})", "x0", "outside [-pi, pi]"},
    {"TargetTheta", R"({"x_des": [100, 0, 0, 0, 0]})", "x_des", "angle theta = 100 rad"},
    {"OmegaOver", R"({"x0": [0, -100.5, 0, 0, 0]})", "x0", "speed omega = -100.5 rad/s is outside [-100, 100]"},
    {"TargetNegativeP2", R"({"x_des": [0, 0, 0, -0.5, 0]})", "x_des", "negative pressure P2"},
    {"WuAllZero", R"({"Wu": [0, 0, 0]})", "Wu", "at least one enabled actuator (actuators \"hybrid\") needs a positive control weight"},
    {"WuOnlyOnMaskedMotor", R"({"Wu": [0, 0, 0.1], "actuators": "pneumatic"})", "Wu", "(actuators \"pneumatic\")"},
    {"WuOnlyOnMaskedValves", R"({"Wu": [0.1, 0.1, 0], "actuators": "motor"})", "Wu", "(actuators \"motor\")"},
    {"NameTooLong", R"({"name": "nnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnn"})", "name", "bytes long; at most 256 are allowed"},
    {"UnknownActuators", R"({"actuators": "both"})", "actuators",
     R"(unknown value "both"; allowed: "hybrid", "motor", "pneumatic")"},
    {"UnknownSlack", R"({"slack": "soft"})", "slack", R"(allowed: "hard", "smooth")"},
    {"UnknownBackend", R"({"backend": "physx"})", "backend", R"(allowed: "analytic", "mujoco")"},
    {"UnknownScheme", R"({"scheme": "rk4"})", "scheme", R"(allowed: "euler", "mujoco")"},
    {"EnumCaseMatters", R"({"backend": "MuJoCo"})", "backend", "unknown value"},
    {"EnumNotString", R"({"slack": 1})", "slack", R"(expected one of "hard", "smooth")"},
    {"MujocoWithEuler", R"({"backend": "mujoco", "scheme": "euler"})", "scheme",
     R"(its own scheme; use "mujoco")"},
    {"NegativeP1", R"({"x0": [0, 0, -0.1, 0, 0]})", "x0", "negative pressure P1"},
    {"NegativeP2", R"({"x0": [0, 0, 0, -1e-9, 0]})", "x0", "negative pressure P2"},
    {"OverflowNumber", R"({"dt": 1e999})", "dt", "number overflow parsing '1e999'"},
    {"OverflowInArray", R"({"name": "a", "x0": [0, -1e999, 0, 0, 0], "dt": 0.01})", "x0",
     "too large for a double"},
};

INSTANTIATE_TEST_SUITE_P(Fields, ScenarioRefusal, ::testing::ValuesIn(kRefusals),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(ScenarioParse, MalformedJsonGivesThePosition) {
  const std::string message = parse_error("{\n  \"dt\": 0.01\n  \"x0\": []\n}");
  EXPECT_EQ(message.rfind("case.json: malformed JSON: ", 0), 0u) << message;
  EXPECT_NE(message.find("line 3, column"), std::string::npos) << message;
  EXPECT_EQ(message.find("[json.exception"), std::string::npos) << message;
}

TEST(ScenarioParse, NanAndInfinityAreNotJson) {
  for (const char* text : {R"({"dt": NaN})", R"({"dt": Infinity})", R"({"dt": -inf})"}) {
    const std::string message = parse_error(text);
    EXPECT_NE(message.find("case.json: malformed JSON"), std::string::npos) << message;
    EXPECT_NE(message.find("line 1, column "), std::string::npos) << message;
  }
}

TEST(ScenarioParse, EmptyTextIsMalformed) {
  EXPECT_NE(parse_error("").find("case.json: malformed JSON"), std::string::npos);
}

TEST(ScenarioParse, TheTopLevelMustBeAnObject) {
  EXPECT_NE(parse_error("[]").find("case.json: expected a JSON object at the top level, got array"),
            std::string::npos);
  EXPECT_NE(parse_error("1.5").find("top level, got number"), std::string::npos);
  EXPECT_NE(parse_error("1e999").find("number overflow"), std::string::npos);
}

TEST(ScenarioParse, AnUnknownKeyIsNamedAndTheKnownOnesListed) {
  const std::string message = parse_error(R"({"horizon": 2.0})");
  EXPECT_NE(message.find(R"(case.json: unknown key "horizon")"), std::string::npos) << message;
  EXPECT_NE(message.find("known keys: name, model, x0, x_des, Wx, Wu, horizon_s, dt, actuators, "
                         "slack, backend, scheme"),
            std::string::npos)
      << message;
}

TEST(ScenarioParse, ARepeatedKeyIsRefused) {
  const std::string message = parse_error(R"({"dt": 0.01, "horizon_s": 1.5, "dt": 0.02})");
  EXPECT_NE(message.find(R"(case.json: key "dt" appears more than once)"), std::string::npos)
      << message;
}

// Doubles that a decimal writer easily gets wrong: non-terminating binary fractions,
// the extremes of the range, subnormals and a negative zero.
Scenario awkward_scenario() {
  Scenario s;
  s.name = "case \"\xce\xb1\" \\ 1\n";
  s.model = "/tmp/my models/ankle.xml";
  s.x0 << 0.1, 1.0 / 3.0, 1e-300, -0.0, 5e-324;
  // Pressures are >= 0 (-0.0 is): the awkward values are in bits, not in physics.
  s.x_des << -0.0, 5e-324, 1.0 / 3.0, -0.0, -1e-300;
  s.Wx << 0.1, 1.0 / 3.0, std::numeric_limits<double>::max(), 5e-324, -0.0;
  s.Wu << 1.0 / 3.0, 0.1, std::numeric_limits<double>::denorm_min();
  s.horizon_s = 0.3;
  s.dt = 0.1;
  s.actuators = ActuatorSet::kMotorOnly;
  s.slack = SlackLaw::kSmooth;
  s.backend = Backend::kMujoco;
  s.scheme = DiscreteScheme::kMujocoEuler;
  return s;
}

TEST(ScenarioRoundTrip, SameScenarioComparesBits) {
  Scenario a, b;
  b.x_des[0] = -0.0;
  EXPECT_FALSE(same_scenario(a, b));
  b.x_des[0] = 0.0;
  EXPECT_TRUE(same_scenario(a, b));
}

TEST(ScenarioRoundTrip, AwkwardDoublesComeBackBitForBit) {
  const Scenario s = awkward_scenario();
  ASSERT_EQ(check_scenario(s), "");
  const std::string text = scenario_to_json(s);
  const Scenario back = parse_scenario(text, "round trip");
  EXPECT_TRUE(same_scenario(back, s)) << text;
  EXPECT_TRUE(std::signbit(back.x0[kP2]));
  EXPECT_EQ(back.x0[kCurrent], 5e-324);
  EXPECT_EQ(scenario_to_json(back), text);
}

TEST(ScenarioRoundTrip, EveryEnumCombinationComesBack) {
  const std::pair<Backend, DiscreteScheme> engines[] = {
      {Backend::kAnalytic, DiscreteScheme::kExplicitEuler},
      {Backend::kAnalytic, DiscreteScheme::kMujocoEuler},
      {Backend::kMujoco, DiscreteScheme::kMujocoEuler}};
  for (auto actuators :
       {ActuatorSet::kHybrid, ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly}) {
    for (auto slack : {SlackLaw::kHard, SlackLaw::kSmooth}) {
      for (auto [backend, scheme] : engines) {
        Scenario s;
        s.actuators = actuators;
        s.slack = slack;
        s.backend = backend;
        s.scheme = scheme;
        EXPECT_TRUE(same_scenario(parse(scenario_to_json(s)), s)) << scenario_to_json(s);
      }
    }
  }
}

TEST(ScenarioJson, EveryKeyIsWrittenInOrderWithTwoSpaceIndent) {
  const std::string text = scenario_to_json(Scenario{});
  EXPECT_EQ(text.rfind("{\n  \"name\": \"\",\n  \"model\": \"\",\n  \"x0\": [\n    -0.7,\n", 0), 0u)
      << text;
  std::size_t at = 0;
  for (const char* key : {"name", "model", "x0", "x_des", "Wx", "Wu", "horizon_s", "dt",
                          "actuators", "slack", "backend", "scheme", "run_mode", "duration_s",
                          "replan_every", "disturbance", "plant", "width", "height", "fps",
                          "time_s"}) {
    const std::size_t found = text.find(std::string("\n  \"") + key + "\": ", at);
    ASSERT_NE(found, std::string::npos) << key << " missing or out of order in\n" << text;
    at = found;
  }
  EXPECT_NE(text.find("\"time_s\": 0.0\n}\n"), std::string::npos) << text;
}

TEST(ScenarioJson, InvalidUtf8IsRefusedWithTheField) {
  Scenario s;
  s.model = "/tmp/\xff.xml";
  try {
    scenario_to_json(s);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("field \"model\": is not valid UTF-8"), std::string::npos)
        << e.what();
  }
}

// Each test gets an empty folder of its own, so parallel ctest runs never collide.
class ScenarioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("has_scenario_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The names in the folder, sorted.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  std::string save_error(const Scenario& s, const fs::path& path) const {
    try {
      save_scenario(s, path);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "(no error)";
  }

  fs::path dir_;
};

TEST_F(ScenarioFiles, SaveThenLoadIsTheSame) {
  const fs::path path = dir_ / "s.json";
  save_scenario(awkward_scenario(), path);
  EXPECT_TRUE(same_scenario(load_scenario(path), awkward_scenario()));
  EXPECT_EQ(read_text(path), scenario_to_json(awkward_scenario()));
  EXPECT_EQ(listing(), std::vector<std::string>{"s.json"});
}

TEST_F(ScenarioFiles, SaveReplacesAnExistingFile) {
  const fs::path path = dir_ / "s.json";
  std::ofstream(path) << "an older, longer file that must disappear completely";
  save_scenario(paper_case(2), path);
  EXPECT_TRUE(same_scenario(load_scenario(path), paper_case(2)));
  EXPECT_EQ(listing(), std::vector<std::string>{"s.json"});
}

TEST_F(ScenarioFiles, SaveIntoAMissingFolderThrowsAndLeavesNothing) {
  const fs::path path = dir_ / "missing" / "s.json";
  const std::string message = save_error(Scenario{}, path);
  EXPECT_EQ(message.rfind(path.string() + ": cannot save", 0), 0u) << message;
  EXPECT_TRUE(listing().empty());
}

TEST_F(ScenarioFiles, SaveOntoAFolderThrowsAndLeavesNothing) {
  // Writing the temporary file succeeds here; the rename is what fails.
  const fs::path path = dir_ / "taken";
  fs::create_directory(path);
  const std::string message = save_error(Scenario{}, path);
  EXPECT_EQ(message.rfind(path.string() + ": cannot save", 0), 0u) << message;
  EXPECT_EQ(listing(), std::vector<std::string>{"taken"});
  EXPECT_TRUE(fs::is_empty(path));
}

TEST_F(ScenarioFiles, AnInvalidScenarioIsNotSavedAndTheOldFileStays) {
  const fs::path path = dir_ / "s.json";
  save_scenario(paper_case(1), path);
  Scenario s;
  s.dt = std::numeric_limits<double>::quiet_NaN();
  const std::string message = save_error(s, path);
  EXPECT_EQ(message.rfind(path.string() + ": not saved", 0), 0u) << message;
  EXPECT_NE(message.find("field \"dt\""), std::string::npos) << message;
  EXPECT_TRUE(same_scenario(load_scenario(path), paper_case(1)));
  EXPECT_EQ(listing(), std::vector<std::string>{"s.json"});
}

TEST_F(ScenarioFiles, LoadingAMissingFileNamesThePath) {
  const fs::path path = dir_ / "nowhere.json";
  try {
    load_scenario(path);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ": cannot open the scenario file: No such file or directory");
  }
}

TEST_F(ScenarioFiles, LoadingAFolderNamesThePath) {
  EXPECT_THROW(
      {
        try {
          load_scenario(dir_);
        } catch (const ScenarioError& e) {
          EXPECT_EQ(std::string(e.what()).rfind(dir_.string() + ": cannot read", 0), 0u)
              << e.what();
          throw;
        }
      },
      ScenarioError);
}

TEST_F(ScenarioFiles, ErrorsInAFileNameThePath) {
  const fs::path path = dir_ / "bad.json";
  std::ofstream(path) << R"({"dt": -1})";
  try {
    load_scenario(path);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": field \"dt\"", 0), 0u) << e.what();
  }
}

// The shipped examples spell out every key; they must stay the paper's cases, in the
// exact form save_scenario writes (after changing a default, rewrite them from it).
TEST(ScenarioAssets, TheShippedCasesAreThePaperCases) {
  for (int which : {1, 2}) {
    const std::string path =
        std::string(HAS_ASSET_DIR) + "/scenarios/case" + std::to_string(which) + ".json";
    EXPECT_TRUE(same_scenario(load_scenario(path), paper_case(which))) << path;
    EXPECT_EQ(read_text(path), scenario_to_json(paper_case(which))) << path;
  }
}

}  // namespace
}  // namespace has
