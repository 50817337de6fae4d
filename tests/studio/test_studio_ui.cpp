// The headless studio driven as a user drives it, by scripted clicks and keys through the
// same paths as the window's events (the input queue, ImGui, the studio's keys), with
// the layout of every named control read back from the status dump:
//  - no message, error, recording state or run mode moves a control: the issue's "click
//    Record, then click the same spot to stop" stops the recording;
//  - the recording is not drawn in the error's red;
//  - a Table I field and a Disturbance field apply a typed value when they lose focus;
//  - the Task section's tracking controls (reference kind, parameters, Wx_run): the plan
//    and its reference drawn, refusals in the status bar, kept in the settings and
//    session files;
//  - the keys of simulate (Tab, Shift+Tab, F1, Esc, [ ], Ctrl+L), the speed keys' range,
//    numbered screenshots with absolute paths;
//  - at 1024x640 every control and status line fits inside the panel's width;
//  - keys typed with xdotool into the window under Xvfb at 3 fps all arrive.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "render/image_io.h"
#include "render/video_writer.h"
#include "scenario/scenario_json.h"
#include "studio_test_support.h"

namespace has::studio {
namespace {

using nlohmann::json;
using test::Exited;
using test::quoted;
using test::read_text;
using test::run_studio;
using test::TempFolder;
using test::write_text;

std::string settings_file(const TempFolder& tmp) {
  const std::string path = tmp / "short.json";
  save_scenario(test::short_case(2), path);
  return path;
}

// Runs `script` headless at `size` in the folder `tmp` (numbered pictures land there).
Exited run_script(const TempFolder& tmp, const std::string& script, const std::string& size = "1280x800") {
  const std::string path = tmp / "session.txt";
  write_text(path, script);
  return run_studio("studio --headless --size " + size + " " + quoted(settings_file(tmp)) + " --script " + quoted(path),
                    tmp, false, "cd " + quoted(tmp.path().string()) + " && ");
}

json status_of(const TempFolder& tmp, const std::string& name) { return json::parse(read_text(tmp / name)); }

// The named controls of the panel (the regions of the window start with "@").
json controls(const json& status) {
  json out = json::object();
  const json& layout = status["layout"];
  for (auto it = layout.begin(); it != layout.end(); ++it)
    if (it.key()[0] != '@') out[it.key()] = it.value();
  return out;
}

// The Files section in view, with what is above it closed, as the issue's user had it.
const char* kFilesInView = "replan\nshow plan off\nshow cost off\nshow task off\nshow files on\n";

TEST(StudioUi, NoMessageErrorRecordingOrModeMovesAControl) {
  TempFolder tmp;
  const Exited run = run_script(
      tmp, std::string(kFilesInView) + "status s0.json\n"
           "screenshot " + tmp / "shot.png" + "\nstatus s1.json\n"   // a message
           "click Record\nrun 0.2\nstatus s2.json\n"                 // recording
           "screenshot " + tmp / "recording.png" + "\n"
           "load " + tmp / "missing.json" + "\nstatus s3.json\n"     // an error
           "mode mpc\nrun 0.1\nstatus s4.json\n"                     // the MPC readout
           "mode feedback\nrun 0.1\nstatus s5.json\nquit\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json s0 = status_of(tmp, "s0.json");
  ASSERT_TRUE(s0["layout"].contains("Record")) << s0["layout"];
  ASSERT_GT(controls(s0).size(), 10u);
  EXPECT_NE(status_of(tmp, "s1.json")["message"], "");
  EXPECT_NE(status_of(tmp, "s2.json")["message"].get<std::string>().find("recording "), std::string::npos);
  EXPECT_NE(status_of(tmp, "s3.json")["error"], "");
  for (const char* later : {"s1.json", "s2.json", "s3.json", "s4.json", "s5.json"})
    EXPECT_EQ(controls(status_of(tmp, later)), controls(s0)) << later << " moved a control";

  // The recording's line is amber, not the error's red (1.0, 0.42, 0.38), and the bar
  // holds it: no pixel of the panel above the bar is red or amber.
  const Image img = read_png(tmp / "recording.png");
  const json bar = s0["layout"]["@status"];
  long red = 0, amber = 0;
  for (int y = bar[1].get<int>(); y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* p = img.at(x, y);
      if (p[0] > 200 && p[1] > 60 && p[1] < 150 && p[2] < 150) ++red;
      if (p[0] > 200 && p[1] > 160 && p[1] < 215 && p[2] < 120) ++amber;
    }
  EXPECT_GT(amber, 20) << "the recording state is shown in the status bar";
  EXPECT_EQ(red, 0) << "recording is not an error";
}

TEST(StudioUi, ClickRecordThenTheSameSpotStopsTheRecording) {
  TempFolder tmp;
  // Where Record is, with nothing shown yet.
  ASSERT_EQ(run_script(tmp, std::string(kFilesInView) + "status where.json\nquit\n").exit_code, 0);
  const json record = status_of(tmp, "where.json")["layout"]["Record"];
  const std::string spot = std::to_string((record[0].get<double>() + record[2].get<double>()) / 2) + " " +
                           std::to_string((record[1].get<double>() + record[3].get<double>()) / 2);
  const Exited run = run_script(tmp, std::string(kFilesInView) + "click " + spot + "\nrun 0.3\nclick " + spot +
                                         "\nrun 0.1\nstatus after.json\nquit\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json after = status_of(tmp, "after.json");
  // 0.3 s at 30 frames per second of simulated time: the first frame and 9 more.
  EXPECT_EQ(after["message"], "wrote " + tmp / "studio-0001.mp4" + " (10 frames)") << after["message"];
  EXPECT_EQ(after["error"], "");
  EXPECT_TRUE(std::filesystem::is_regular_file(tmp / "studio-0001.mp4"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "studio-0001.png")) << "the second click hit Screenshot";
}

TEST(StudioUi, TypedValuesApplyWhenTheFieldLosesFocus) {
  TempFolder tmp;
  // Ctrl+A selects the field's text, the keys replace it, Backspace corrects it, and a
  // click elsewhere (no Enter) applies it.
  const Exited run = run_script(
      tmp, "set disturbance {\"kind\": \"step\", \"time_s\": 0.2, \"torque\": 1}\n"
           "replan\nshow plan off\nshow run off\nshow task off\nshow cost off\nshow plant on\nshow disturbance on\n"
           "click plant alpha\nkey ctrl+a\ntype 8000\nkey backspace\nkey backspace\nclick plant hint\n"
           "click torque [N m]\nkey ctrl+a\ntype -2.5\nclick plant hint\nstatus typed.json\nquit\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json s = status_of(tmp, "typed.json");
  EXPECT_EQ(s["error"], "");
  EXPECT_EQ(s["settings"]["plant"]["alpha"], 80.0) << s["settings"];
  EXPECT_EQ(s["settings"]["disturbance"]["torque"], -2.5) << s["settings"];
}

TEST(StudioUi, ATypedHorizonIsRoundedToWholeStepsAndSaysSo) {
  TempFolder tmp;
  const Exited run = run_script(tmp, "replan\nshow plan off\nshow run off\nclick ctrl+horizon\nkey ctrl+a\ntype 1.234\n"
                                     "key enter\nstatus typed.json\nquit\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json s = status_of(tmp, "typed.json");
  EXPECT_EQ(s["settings"]["horizon_s"], 1.23);
  EXPECT_EQ(s["message"], "horizon 1.234 s rounded to 1.23 s (123 steps of 0.01 s)");
}

TEST(StudioUi, SimulatesKeysAndNumberedScreenshots) {
  TempFolder tmp;
  std::string script = "replan\n";
  for (int i = 0; i < 8; ++i) script += "key -\n";
  script += "status slow.json\n";
  for (int i = 0; i < 10; ++i) script += "key shift+=\n";
  script +=
      "status fast.json\nkey f12\nkey f12\nstatus shots.json\n"
      "key tab\nkey shift+tab\nkey ]\nkey f1\nkey space\nstatus hidden.json\n"
      "key tab\nkey shift+tab\nkey [\nkey escape\nkey ctrl+l\nkey space\nstatus back.json\nquit\n";
  const Exited run = run_script(tmp, script);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(status_of(tmp, "slow.json")["run"]["speed"], 1.0 / 32.0) << "the slider's lower end";
  EXPECT_EQ(status_of(tmp, "fast.json")["run"]["speed"], 8.0) << "the slider's upper end";
  EXPECT_TRUE(std::filesystem::is_regular_file(tmp / "studio-0001.png"));
  EXPECT_TRUE(std::filesystem::is_regular_file(tmp / "studio-0002.png")) << "the second did not overwrite the first";
  EXPECT_EQ(status_of(tmp, "shots.json")["message"], "wrote " + tmp / "studio-0002.png");
  const json hidden = status_of(tmp, "hidden.json")["layout"]["@shown"];
  EXPECT_EQ(hidden["panel"], false);
  EXPECT_EQ(hidden["plots"], false);
  EXPECT_EQ(hidden["help"], true);
  EXPECT_EQ(hidden["camera"], "camera side") << "the MJCF's camera after the free one";
  EXPECT_EQ(status_of(tmp, "hidden.json")["layout"]["@view"][0], 0.0) << "the view takes the panel's place";
  EXPECT_EQ(status_of(tmp, "hidden.json")["run"]["paused"], true) << "space pauses";
  const json back = status_of(tmp, "back.json");
  EXPECT_EQ(back["layout"]["@shown"]["panel"], true);
  EXPECT_EQ(back["layout"]["@shown"]["plots"], true);
  EXPECT_EQ(back["layout"]["@shown"]["help"], false) << "Esc closes the overlay";
  EXPECT_EQ(back["layout"]["@shown"]["camera"], "free camera");
  EXPECT_EQ(back["run"]["paused"], false) << "and resumes";
  EXPECT_EQ(back["message"].get<std::string>().rfind("opened model /", 0), 0u) << back["message"];
}

TEST(StudioUi, AtTheSmallestSupportedSizeEveryControlFitsThePanel) {
  TempFolder tmp;
  const Exited run = run_script(tmp, "replan\nstatus small.json\nquit\n", "1024x640");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json s = status_of(tmp, "small.json");
  const double right = s["layout"]["panel"][2].get<double>();
  ASSERT_TRUE(s["layout"].contains("termination")) << "the plan's termination line";
  const json named = controls(s);
  for (auto it = named.begin(); it != named.end(); ++it)
    EXPECT_LE(it.value()[2].get<double>(), right) << it.key() << " is cut off at the panel's edge";
  EXPECT_EQ(s["layout"]["@status"][3], 640.0);
}

// Issue 10: at the default 1280x800 the weights are reached without scrolling. With the
// sections open as the studio starts (Plan, Run, Task, Cost weights), every Wx and Wu
// slider lies inside the panel's window and above the status bar. Catches a panel whose
// sections above the weights grow by a few lines.
TEST(StudioUi, At1280x800TheWeightsAreInViewWithoutScrolling) {
  TempFolder tmp;
  const Exited run = run_script(tmp, "replan\nstatus default.json\nquit\n", "1280x800");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json layout = status_of(tmp, "default.json")["layout"];
  const json panel = layout["panel"];
  const double bottom = std::min(panel[3].get<double>(), layout["@status"][1].get<double>());
  int weights = 0;
  for (auto it = layout.begin(); it != layout.end(); ++it) {
    if (it.key().rfind("Wx ", 0) != 0 && it.key().rfind("Wu ", 0) != 0) continue;
    ++weights;
    EXPECT_GE(it.value()[1].get<double>(), panel[1].get<double>()) << it.key() << " above the panel";
    EXPECT_LE(it.value()[3].get<double>(), bottom) << it.key() << " below the fold (panel ends at "
                                                   << bottom << ")";
  }
  EXPECT_EQ(weights, 8) << "five Wx and three Wu sliders";
}

// The fps session's drag phase (`drag SECONDS NAME`) drags the slider through the same
// path as the mouse: the weight leaves its value, auto re-plan posts requests for the
// new values, and the frames drawn meanwhile are counted. Catches a drag that never
// presses (the value stays), or one that never releases (the next click is swallowed).
TEST(StudioUi, AScriptedDragMovesTheSliderAndReplans) {
  TempFolder tmp;
  const Exited run = run_script(
      tmp, "replan\nstatus before.json\ndrag 1.5 Wx theta\nstatus dragged.json\nwait\n"
           "show plan off\nshow run off\nclick Wu vm\nstatus after.json\nquit\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json before = status_of(tmp, "before.json"), dragged = status_of(tmp, "dragged.json");
  EXPECT_EQ(before["settings"]["Wx"][0], 100.0);
  EXPECT_NE(dragged["settings"]["Wx"][0], 100.0) << "the drag moved the slider";
  EXPECT_EQ(dragged["settings"]["Wx"][1], before["settings"]["Wx"][1]) << "and only that one";
  const json after = status_of(tmp, "after.json");
  EXPECT_GT(after["plan"]["request_id"].get<double>(), before["plan"]["request_id"].get<double>())
      << "the dragged values were planned";
  // At least the press and the release are frames of their own (a frame can take half a
  // second under ASan on a loaded machine, so no more is asked of 1.5 s).
  EXPECT_GE(dragged["frames"]["frames"].get<int>(), 2) << "frames drawn while dragging";
  EXPECT_EQ(after["settings"]["Wx"][0], dragged["settings"]["Wx"][0])
      << "released: a click elsewhere does not move it";
}

TEST(StudioUi, ASessionFileKeepsTheWholeSessionAndABadOneChangesNothing) {
  TempFolder tmp;
  write_text(tmp / "v2.json", R"({"studio_session": 2, "scenario": {}})");
  write_text(tmp / "turbo.json", R"({"studio_session": 1, "scenario": {}, "planner": {"turbo": true}})");
  write_text(tmp / "bad_wx.json", R"({"studio_session": 1, "scenario": {"Wx": [1, 2]}})");
  write_text(tmp / "cut.json", R"({"studio_session": 1, "scen)");
  std::string script =
      "preset case1\nset Wx 50 20 0 0 0\nspeed 0.25\nloop off\npause\nplanner escape off\nplanner iterations 40\n"
      "show ghosts off\nshow plots off\ncompare on\ncamera 45 -20 2.5\nwait\nsave_session " + tmp / "a.json" + "\n"
      "preset case2\nset Wx 100 20 0 0 0\nspeed 2\nloop on\nresume\nplanner escape on\nplanner iterations 300\n"
      "show ghosts on\nshow plots on\ncompare off\ncamera 90 -5 4\nwait\nstatus changed.json\n";
  for (const char* bad : {"v2.json", "turbo.json", "bad_wx.json", "cut.json", "missing.json"})
    script += "load_session " + tmp / bad + "\nstatus " + std::string(bad) + ".status\n";
  script += "load_session " + tmp / "a.json" + "\nwait\nstatus loaded.json\nquit\n";
  const Exited run = run_script(tmp, script);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json changed = status_of(tmp, "changed.json"), loaded = status_of(tmp, "loaded.json");
  EXPECT_EQ(loaded["error"], "");
  EXPECT_EQ(loaded["settings"]["Wx"][0], 50.0);
  EXPECT_EQ(loaded["settings"]["x0"], json::parse(scenario_to_json(paper_case(1)))["x0"]) << "Case 1's start";
  EXPECT_EQ(loaded["run"]["speed"], 0.25);
  EXPECT_EQ(loaded["run"]["loop"], false);
  EXPECT_EQ(loaded["run"]["paused"], true);
  EXPECT_EQ(loaded["planner"]["escape"], false);
  EXPECT_EQ(loaded["planner"]["max_iterations"], 40);
  EXPECT_EQ(loaded["layout"]["@shown"]["ghosts"], false);
  EXPECT_EQ(loaded["layout"]["@shown"]["plots"], false);
  EXPECT_EQ(loaded["layout"]["@shown"]["camera_pose"], json::parse("[45.0, -20.0, 2.5]"));
  EXPECT_EQ(loaded["comparison"]["overlay"], true);
  EXPECT_EQ(loaded["comparison"]["complete"], true) << "the overlay is planned again for the loaded task";
  const struct {
    const char* file;
    const char* names;
  } refusals[] = {{"v2.json", "version 2 is not supported"},
                  {"turbo.json", "field \"planner.turbo\": unknown key"},
                  {"bad_wx.json", "field \"Wx\""},
                  {"cut.json", "malformed JSON"},
                  {"missing.json", "cannot open"}};
  for (const auto& r : refusals) {
    const json s = status_of(tmp, std::string(r.file) + ".status");
    EXPECT_NE(s["error"].get<std::string>().find(r.names), std::string::npos) << r.file << ": " << s["error"];
    EXPECT_NE(s["error"].get<std::string>().find("nothing changed"), std::string::npos) << s["error"];
    EXPECT_EQ(s["settings"], changed["settings"]) << r.file;
    EXPECT_EQ(s["run"]["speed"], changed["run"]["speed"]) << r.file;
    EXPECT_EQ(s["planner"], changed["planner"]) << r.file;
    EXPECT_EQ(s["layout"]["@shown"], changed["layout"]["@shown"]) << r.file;
  }
}

TEST(StudioUi, TheTrialExportsAsCsvStepByStep) {
  TempFolder tmp;
  const Exited run = run_script(tmp, "export " + tmp / "early.csv" + "\nstatus early.json\nreplan\nrun 0.3\nexport " +
                                         tmp / "trial.csv" + "\nstatus trial.json\nquit\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(status_of(tmp, "early.json")["error"].get<std::string>().find("nothing has run yet"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(tmp / "early.csv"));
  EXPECT_EQ(status_of(tmp, "trial.json")["message"], "wrote " + tmp / "trial.csv" + " (30 steps of the trial)");
  const std::vector<std::string> lines = test::lines_of(read_text(tmp / "trial.csv"));
  ASSERT_EQ(lines.size(), 31u) << "the header and one row per control step of 0.3 s at dt = 0.01";
  EXPECT_EQ(lines[0].rfind(test::kCsvHeader, 0), 0u) << lines[0];
  // The last row is the step from t = 0.29 s (times as written: exact multiples of dt).
  EXPECT_EQ(test::split(lines.back(), ',')[0].substr(0, 4), "0.29") << lines.back();
}

// The issue's own reproduction: keys typed with xdotool into the window under Xvfb while
// every frame takes 300 ms (about 3 fps). ImGui 1.86 fed straight from GLFW lost
// Ctrl+A and most Backspaces there; through the queue every key arrives.
TEST(StudioUi, KeysTypedWithXdotoolAtThreeFramesASecondAreAllApplied) {
  ASSERT_FALSE(find_on_path("xvfb-run").empty()) << "xvfb-run is not installed (scripts/setup.sh installs xvfb)";
  ASSERT_FALSE(find_on_path("xdotool").empty()) << "xdotool is not installed (scripts/setup.sh installs it)";
  TempFolder tmp;
  const std::string sections = "replan\nshow plan off\nshow run off\nshow task off\nshow cost off\nshow plant on\n";
  // Where the field is: the window's layout is the headless one at the same size.
  ASSERT_EQ(run_script(tmp, sections + "status where.json\nquit\n").exit_code, 0);
  const json field = status_of(tmp, "where.json")["layout"]["plant alpha"];
  const int x = static_cast<int>((field[0].get<double>() + field[2].get<double>()) / 2);
  const int y = static_cast<int>((field[1].get<double>() + field[3].get<double>()) / 2);
  const std::string script = tmp / "window.txt", ready = tmp / "ready.json", typed = tmp / "typed.flag";
  write_text(script, sections + "throttle 300\nstatus " + ready + "\nawait " + typed + "\nthrottle 0\nstatus " +
                         tmp / "typed.json" + "\nquit\n");
  // In one X session: the studio, then (once it is ready) the keys, then the cue.
  const std::string keys =
      "for i in $(seq 600); do [ -f " + quoted(ready) + " ] && break; sleep 0.1; done; "
      "xdotool mousemove " + std::to_string(x) + " " + std::to_string(y) + " click 1; sleep 1; "
      "xdotool key --delay 15 ctrl+a; xdotool type --delay 15 12345678; "
      "xdotool key --delay 15 BackSpace BackSpace BackSpace BackSpace BackSpace Return; touch " + quoted(typed);
  const std::string inner = quoted(HAS_STUDIO_EXE) + " studio " + quoted(settings_file(tmp)) + " --script " +
                            quoted(script) + " & pid=$!; " + keys + "; wait $pid";
  const std::string out = tmp / "out.txt";
  const std::string command = "xvfb-run -a -s '-screen 0 1280x800x24' sh -c " + quoted(inner) + " > " + quoted(out) +
                              " 2>&1 </dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(out);
  const json s = status_of(tmp, "typed.json");
  EXPECT_EQ(s["settings"]["plant"]["alpha"], 123.0) << "Ctrl+A, 12345678, five Backspaces, Enter: " << s["settings"];
  EXPECT_EQ(s["error"], "");
  EXPECT_LT(s["frames"]["fps"].get<double>(), 5.0) << "the keys came at a low frame rate";
}

// Pixels of the reference's cyan (studio_plots.h, kReferenceColour) inside the plots:
// no other line, panel or text of the studio has red below 100 with green and blue
// above 190 (the plan's blue has green 150, the motor's green blue 110).
long reference_pixels(const Image& img, const json& plots) {
  long n = 0;
  for (int y = plots[1].get<int>(); y < std::min(img.height, plots[3].get<int>()); ++y)
    for (int x = plots[0].get<int>(); x < std::min(img.width, plots[2].get<int>()); ++x) {
      const unsigned char* p = img.at(x, y);
      if (p[0] < 100 && p[1] > 190 && p[2] > 190) ++n;
    }
  return n;
}

// The Task section's tracking controls as a user drives them: "tracking" gives a sine
// and the gait task's running weight, planned with the reference drawn in the angle
// plot; typed parameters apply on Enter and on a click elsewhere, a value the scenario
// refuses and text that is no number are refused in the status bar with the settings
// kept; the settings file and the session file keep the reference; point-to-point
// drops it from the plan and the plot, and the session file brings it back.
TEST(StudioUi, TheTaskSectionSwitchesToTrackingASineAndKeepsItInTheFiles) {
  TempFolder tmp;
  const std::string typed_then_click = "\nkey ctrl+a\ntype ";
  const Exited run = run_script(
      tmp, "replan\nshow plan off\nshow run off\nshow cost off\nshow task on\n"
           "click tracking\nreplan\nrun 0.2\nstatus tracking.json\nscreenshot " + tmp / "tracking.png" + "\n"
           "click amplitude [rad]" + typed_then_click + "0.15\nkey enter\nreplan\nstatus typed.json\n"
           "click amplitude [rad]" + typed_then_click + "9\nkey enter\nstatus refused.json\n"
           "click f [Hz]" + typed_then_click + "1..5\nclick reference sine\nstatus not_a_number.json\n"
           "click Wx_run theta" + typed_then_click + "300\nclick reference sine\nreplan\nstatus weight.json\n"
           "save " + tmp / "tracking_settings.json" + "\nsave_session " + tmp / "tracking_session.json" + "\n"
           "click point-to-point\nreplan\nrun 0.2\nstatus p2p.json\nscreenshot " + tmp / "p2p.png" + "\n"
           "load_session " + tmp / "tracking_session.json" + "\nreplan\nstatus reloaded.json\nquit\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;

  const json tracking = status_of(tmp, "tracking.json");
  EXPECT_EQ(tracking["error"], "");
  const json sine = {{"kind", "sine"}, {"amplitude", 0.2}, {"frequency_hz", 1.0}, {"offset", 0.0}};
  EXPECT_EQ(tracking["settings"]["reference"], sine) << tracking["settings"];
  EXPECT_EQ(tracking["settings"]["Wx_run"], json({200.0, 0.5, 0.0, 0.0, 0.0}));
  ASSERT_FALSE(tracking["plan"].is_null());
  const json plots = tracking["layout"]["@plots"];
  EXPECT_GT(reference_pixels(read_png(tmp / "tracking.png"), plots), 40) << "the reference is drawn";

  const json typed = status_of(tmp, "typed.json");
  EXPECT_EQ(typed["error"], "");
  EXPECT_EQ(typed["settings"]["reference"]["amplitude"], 0.15);
  // 9 rad is outside [0, pi]: refused, naming the field, and 0.15 stays.
  const json refused = status_of(tmp, "refused.json");
  EXPECT_NE(refused["error"].get<std::string>().find("\"reference\""), std::string::npos) << refused["error"];
  EXPECT_NE(refused["error"].get<std::string>().find("amplitude"), std::string::npos) << refused["error"];
  EXPECT_EQ(refused["settings"]["reference"]["amplitude"], 0.15);
  const json nan = status_of(tmp, "not_a_number.json");
  // (The field takes only the characters of a number; "1..5" is made of them.)
  EXPECT_EQ(nan["error"], "\"1..5\" is not a number: f [Hz] stays 1");
  EXPECT_EQ(nan["settings"]["reference"]["frequency_hz"], 1.0);
  const json weight = status_of(tmp, "weight.json");
  EXPECT_EQ(weight["settings"]["Wx_run"][0], 300.0);

  const Scenario saved = load_scenario(tmp / "tracking_settings.json");
  EXPECT_EQ(saved.reference.kind, ReferenceKind::kSine);
  EXPECT_EQ(saved.reference.amplitude, 0.15);
  EXPECT_EQ(saved.Wx_run[kTheta], 300.0);

  const json p2p = status_of(tmp, "p2p.json");
  EXPECT_FALSE(p2p["settings"].contains("reference")) << p2p["settings"];
  EXPECT_FALSE(p2p["settings"].contains("Wx_run"));
  EXPECT_EQ(reference_pixels(read_png(tmp / "p2p.png"), plots), 0) << "a point-to-point plan has no reference";
  const json reloaded = status_of(tmp, "reloaded.json");
  EXPECT_EQ(reloaded["settings"]["reference"], weight["settings"]["reference"]);
  EXPECT_EQ(reloaded["settings"]["Wx_run"], weight["settings"]["Wx_run"]);
}

}  // namespace
}  // namespace has::studio
