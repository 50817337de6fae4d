// Loading assets/ankle.xml: Table I read back, bad models refused with a clear message,
// and several models with different parameters sharing the global callbacks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "model/ankle_model.h"
#include "model/mujoco_messages.h"
#include "model/reference_dynamics.h"

namespace has {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes the default MJCF with one substring replaced to a temporary file.
std::string variant(const std::string& from, const std::string& to) {
  std::string xml = read_text(default_model_path());
  const auto at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << "the asset no longer contains " << from;
  if (at != std::string::npos) xml.replace(at, from.size(), to);
  const auto path = std::filesystem::temp_directory_path() /
                    ("has_variant_" + std::to_string(std::hash<std::string>{}(from + to)) + ".xml");
  std::ofstream(path) << xml;
  return path.string();
}

std::string load_error(const std::string& path) {
  try {
    load_ankle_model(path);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(AnkleModel, TableOneValuesReadBackFromTheMjcf) {
  ModelPtr m = load_ankle_model(default_model_path());
  const PlantParameters p = read_plant_parameters(m.get());
  EXPECT_DOUBLE_EQ(p.Lp, 1.0);
  EXPECT_DOUBLE_EQ(p.Rp, 1.0);
  EXPECT_DOUBLE_EQ(p.alpha, 100.0);
  EXPECT_DOUBLE_EQ(p.beta, 1.0);
  EXPECT_DOUBLE_EQ(p.gamma, 0.0);
  EXPECT_DOUBLE_EQ(p.keps, 0.5);
  EXPECT_DOUBLE_EQ(p.r, 0.5);
  EXPECT_DOUBLE_EQ(p.Lm, 0.01);
  EXPECT_DOUBLE_EQ(p.Rm, 1.0);
  EXPECT_DOUBLE_EQ(p.vc, 0.01);
  EXPECT_DOUBLE_EQ(p.ki, 2.0);
  EXPECT_NEAR(p.I, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.mu, 0.001);
  EXPECT_DOUBLE_EQ(p.m, 1.0);
  EXPECT_NEAR(p.s, 0.25, 1e-12);
  EXPECT_NEAR(p.g, 9.81, 1e-12);
  EXPECT_DOUBLE_EQ(p.L0, p.r);
  EXPECT_EQ(p.slack, SlackLaw::kHard);
  EXPECT_FALSE(std::isfinite(p.tau_m_max));
  const ControlBounds b = read_control_bounds(m.get());
  EXPECT_EQ(b.lower, ControlBounds{}.lower);
  EXPECT_EQ(b.upper, ControlBounds{}.upper);
}

TEST(AnkleModel, EditingTheXmlChangesThePlant) {
  const std::string path = variant("gainprm=\"2.0\"", "gainprm=\"3.5\"");
  ModelPtr m = load_ankle_model(path);
  EXPECT_DOUBLE_EQ(read_plant_parameters(m.get()).ki, 3.5);
}

TEST(AnkleModel, WrittenParametersReadBack) {
  ModelPtr m = load_ankle_model(default_model_path());
  PlantParameters p = read_plant_parameters(m.get());
  p.alpha = 80.0;
  p.Lp = 1.2;
  p.I = 1.3;
  p.s = 0.3;
  p.m = 1.1;
  p.tau_m_max = 1.5;
  p.slack = SlackLaw::kSmooth;
  write_plant_parameters(p, m.get());
  const PlantParameters q = read_plant_parameters(m.get());
  EXPECT_DOUBLE_EQ(q.alpha, 80.0);
  EXPECT_DOUBLE_EQ(q.Lp, 1.2);
  EXPECT_NEAR(q.I, 1.3, 1e-12);
  EXPECT_NEAR(q.s, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(q.m, 1.1);
  EXPECT_DOUBLE_EQ(q.tau_m_max, 1.5);
  EXPECT_EQ(q.slack, SlackLaw::kSmooth);
}

TEST(AnkleModelErrors, MissingFileIsNamed) {
  const std::string error = load_error("/nonexistent/ankle.xml");
  EXPECT_NE(error.find("/nonexistent/ankle.xml"), std::string::npos) << error;
  EXPECT_NE(error.find("no such file"), std::string::npos) << error;
}

TEST(AnkleModelErrors, MalformedXmlReportsTheParser) {
  const std::string error = load_error(variant("</actuator>", "</actuatorr>"));
  EXPECT_NE(error.find("cannot load model"), std::string::npos) << error;
  EXPECT_GT(error.size(), std::string("cannot load model ").size() + 20) << error;
}

TEST(AnkleModelErrors, WrongActuatorsAreRefused) {
  EXPECT_NE(load_error(variant("dyntype=\"user\" dynprm=\"0.01", "dyntype=\"none\" dynprm=\"0.01"))
                .find("actuator"),
            std::string::npos);
  EXPECT_NE(load_error(variant("gaintype=\"user\" gainprm=\"2.0\"", "gaintype=\"fixed\" gainprm=\"2.0\""))
                .find("dyntype, gaintype and biastype"),
            std::string::npos);
  EXPECT_NE(load_error(variant("gear=\"1\" user=\"2\"", "gear=\"1\" user=\"1\"")).find("kind"),
            std::string::npos);
  EXPECT_NE(load_error(variant("gear=\"-0.5\"", "gear=\"-0.4\"")).find("gears"), std::string::npos);
  EXPECT_NE(load_error(variant("integrator=\"Euler\"", "integrator=\"RK4\"")).find("Euler"),
            std::string::npos);
}

TEST(AnkleModelErrors, NonFiniteParameterIsNamed) {
  // Both valves must agree, so replace the shared gainprm in both places.
  std::string xml = read_text(default_model_path());
  for (auto at = xml.find("100.0 1.0 0.5"); at != std::string::npos; at = xml.find("100.0 1.0 0.5"))
    xml.replace(at, 5, "inf");
  const auto path = std::filesystem::temp_directory_path() / "has_variant_inf.xml";
  std::ofstream(path) << xml;
  const std::string error = load_error(path.string());
  EXPECT_NE(error.find("alpha"), std::string::npos) << error;
}

// MuJoCo warns ("XML contains a 'NaN'") on stdout and compiles the motor unlimited;
// with the handlers of model/mujoco_messages.h the warning is the load's error.
TEST(AnkleModelErrors, ANanCtrlrangeIsRefusedWithMujocosWarning) {
  const std::string error = load_error(variant("ctrlrange=\"-1 1\"", "ctrlrange=\"nan 1\""));
  EXPECT_NE(error.find("cannot use model"), std::string::npos) << error;
  EXPECT_NE(error.find("MuJoCo warned"), std::string::npos) << error;
  EXPECT_NE(error.find("NaN"), std::string::npos) << error;
  EXPECT_TRUE(take_mujoco_warnings().empty()) << "the load's warnings were left for the next reader";
}

// MuJoCo's compiler refuses an inverted range itself; an infinite one it accepts.
TEST(AnkleModelErrors, AnInvertedOrInfiniteCtrlrangeIsRefused) {
  EXPECT_NE(load_error(variant("ctrlrange=\"-1 1\"", "ctrlrange=\"1 -1\"")).find("invalid control range"),
            std::string::npos);
  const std::string error = load_error(variant("ctrlrange=\"-1 1\"", "ctrlrange=\"-inf 1\""));
  EXPECT_NE(error.find("actuator 2 must have a finite ctrlrange with lower < upper"), std::string::npos) << error;
}

// Parameters that the old check let through (issue 9): each named in the error.
TEST(AnkleModelErrors, UnphysicalParametersAreNamed) {
  const std::string valve_gain = "gainprm=\"100.0 1.0 0.5 0.5 0 0.01\"";
  const std::string valve_dyn = "dynprm=\"1.0 1.0\"";
  const auto both_valves = [](const std::string& from, const std::string& to) {
    std::string xml = read_text(default_model_path());
    for (auto at = xml.find(from); at != std::string::npos; at = xml.find(from)) xml.replace(at, from.size(), to);
    const auto path = std::filesystem::temp_directory_path() /
                      ("has_valves_" + std::to_string(std::hash<std::string>{}(to)) + ".xml");
    std::ofstream(path) << xml;
    return path.string();
  };
  EXPECT_NE(load_error(variant("dynprm=\"0.01 1.0 0.01\"", "dynprm=\"0.01 -1.0 0.01\"")).find("parameter Rm must be positive"),
            std::string::npos);
  EXPECT_NE(load_error(variant("gainprm=\"2.0\"", "gainprm=\"0\"")).find("parameter ki must not be zero"),
            std::string::npos);
  EXPECT_NE(load_error(both_valves(valve_dyn, "dynprm=\"1.0 -1.0\"")).find("parameter Rp must be positive"),
            std::string::npos);
  EXPECT_NE(load_error(both_valves(valve_gain, "gainprm=\"-100.0 1.0 0.5 0.5 0 0.01\"")).find("parameter alpha must be positive"),
            std::string::npos);
}

// The planner gives tendons empty paths (ankle/mujoco_dynamics.h), which is only
// right while they carry no force: each way a tendon could is refused by name.
TEST(AnkleModelErrors, TendonsThatCouldCarryForceAreRefused) {
  for (const std::string attribute :
       {"stiffness=\"3\"", "damping=\"0.2\"", "frictionloss=\"0.1\"", "limited=\"true\" range=\"0.1 2\""}) {
    const std::string error = load_error(variant("<spatial name=\"string2\">", "<spatial name=\"string2\" " + attribute + ">"));
    EXPECT_NE(error.find("tendons are for display only"), std::string::npos) << attribute << ": " << error;
  }
}

// mju_error would print and exit the process; it throws instead, and warnings are
// collected per thread, not printed.
TEST(MujocoMessages, ErrorsThrowAndWarningsAreCollected) {
  install_mujoco_message_handlers();
  take_mujoco_warnings();
  testing::internal::CaptureStdout();
  mju_warning_i("a test warning %d", 7);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(take_mujoco_warnings(), std::vector<std::string>{"a test warning 7"});
  EXPECT_TRUE(take_mujoco_warnings().empty());
  try {
    mju_error("a test error");
    FAIL() << "mju_error returned";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "MuJoCo error: a test error");
  }
}

TEST(AnkleModelErrors, NonFiniteParameterIsRefusedWhenWritten) {
  ModelPtr m = load_ankle_model(default_model_path());
  PlantParameters p = read_plant_parameters(m.get());
  p.Rm = std::nan("");
  EXPECT_THROW(write_plant_parameters(p, m.get()), ModelError);
  EXPECT_DOUBLE_EQ(read_plant_parameters(m.get()).Rm, 1.0);  // the model is untouched
}

// Two models with different plants stepping at once on two threads: each must follow
// its own parameters, which only holds if the callbacks read them from their mjModel.
TEST(AnkleModel, CallbacksServeSeveralModelsOnSeveralThreads) {
  ModelPtr a = load_ankle_model(default_model_path());
  ModelPtr b = load_ankle_model(default_model_path());
  PlantParameters pb = read_plant_parameters(b.get());
  pb.alpha = 50.0;
  pb.Lm = 0.02;
  write_plant_parameters(pb, b.get());
  auto run = [](mjModel* m, double* error) {
    const PlantParameters p = read_plant_parameters(m);
    DataPtr d(mj_makeData(m));
    State x(-0.5, 0.2, 0.3, 0.1, 0.0);
    write_state(m, x, d.get());
    const Control u(0.7, 0.1, 0.4);
    for (int j = 0; j < kControlDim; ++j) d->ctrl[j] = u[j];
    for (int k = 0; k < 2000; ++k) {
      mj_step(m, d.get());
      x = discrete_step(p, DiscreteScheme::kMujocoEuler, m->opt.timestep, x, u);
    }
    *error = (read_state(m, d.get()) - x).cwiseAbs().maxCoeff();
  };
  double error_a = 1.0, error_b = 1.0;
  std::thread ta(run, a.get(), &error_a), tb(run, b.get(), &error_b);
  ta.join();
  tb.join();
  EXPECT_LT(error_a, 1e-9);
  EXPECT_LT(error_b, 1e-9);
}

}  // namespace
}  // namespace has
