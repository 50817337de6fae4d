// hybrid-studio studio as a user (or CI) runs it: a scripted session in a window under
// xvfb-run and the same headless through OSMesa; each exits 0 and writes a screenshot
// in which both the ImGui panel and the MuJoCo scene are present (checked by their
// pixels). Also: the totals of the status dump follow the mask and the weights, settings
// round-trip through the executable, a bad settings file or MJCF leaves the session as
// it was with the error visible in the panel, and without a display the studio says so.
// Nothing here is timed.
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

// The layout at 1280x800 (app/studio/studio_layout.cpp): the panel is the left 30 %
// (384 px), the status bar the bottom 84 px (4 lines of 17 px and its padding), the
// plots 34 % of the rest above it (243 px), the 3D view the rest.
constexpr int kWidth = 1280, kHeight = 800, kPanelRight = 384, kStatusTop = 800 - 84, kViewBottom = kStatusTop - 243;

struct Region {
  int x0, y0, x1, y1;  // pixels, y down, [x0, x1) x [y0, y1)
};

double fraction(const Image& img, const Region& r, bool (*test)(const unsigned char*)) {
  long hits = 0, all = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x, ++all)
      if (test(img.at(x, y))) ++hits;
  return all ? static_cast<double>(hits) / all : 0.0;
}

// ImGui's dark style: WindowBg (0.06, 0.06, 0.06) at alpha 0.94, a near-black grey.
bool imgui_window_background(const unsigned char* p) {
  return std::abs(p[0] - 16) <= 5 && std::abs(p[1] - 16) <= 5 && std::abs(p[2] - 16) <= 5;
}
// ImGui's text: near white.
bool imgui_text(const unsigned char* p) { return p[0] > 200 && p[1] > 200 && p[2] > 200; }
// The view's backdrop, the mean of the MJCF's skybox gradient from (0.93, 0.94, 0.96)
// to (0.80, 0.83, 0.88) (render/backdrop.h): light, slightly blue grey.
bool sky(const unsigned char* p) {
  return p[0] >= 190 && p[0] <= 245 && p[2] >= p[0] && p[2] - p[0] <= 25 && p[1] >= p[0];
}
// The link's material (0.15, 0.35, 0.80): blue well above red and green.
bool link_blue(const unsigned char* p) { return p[2] > 60 && p[2] - p[0] > 60 && p[2] - p[1] > 35; }
// The panel's error text, (1.0, 0.42, 0.38).
bool error_red(const unsigned char* p) { return p[0] > 200 && p[1] < 150 && p[2] < 150 && p[1] > 60; }

void expect_panel_and_scene(const std::string& png) {
  const Image img = read_png(png);
  ASSERT_EQ(img.width, kWidth);
  ASSERT_EQ(img.height, kHeight);
  const Region panel{8, 60, kPanelRight - 16, kStatusTop - 8};
  const Region view{kPanelRight + 4, 40, kWidth - 4, kViewBottom - 4};
  EXPECT_GT(fraction(img, panel, imgui_window_background), 0.4) << "no ImGui panel in " << png;
  EXPECT_GT(fraction(img, panel, imgui_text), 0.005) << "no text in the panel of " << png;
  EXPECT_LT(fraction(img, panel, sky), 0.01) << "the scene covers the panel in " << png;
  EXPECT_GT(fraction(img, view, sky), 0.2) << "no sky backdrop in the view of " << png;
  EXPECT_GT(fraction(img, view, link_blue), 0.002) << "no blue link in the view of " << png;
  EXPECT_LT(fraction(img, view, imgui_window_background), 0.05) << "the view is not drawn in " << png;
}

// A settings file with a short horizon, so that every plan takes a moment.
std::string short_settings(const TempFolder& tmp, int which = 1) {
  const std::string path = tmp / ("short_case" + std::to_string(which) + ".json");
  save_scenario(test::short_case(which), path);
  return path;
}

std::string session_script(const TempFolder& tmp, const std::string& name, const std::string& text) {
  const std::string path = tmp / name;
  write_text(path, text);
  return path;
}

bool have_xvfb() { return !find_on_path("xvfb-run").empty(); }

TEST(StudioExecutable, AScriptedSessionInAWindowUnderXvfbShowsPanelAndScene) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  TempFolder tmp;
  const std::string shot = tmp / "window.png", status = tmp / "status.json";
  const std::string script = session_script(
      tmp, "window.txt", "replan\nrun 0.3\nscreenshot " + shot + "\nstatus " + status + "\nquit\n");
  const Exited run = run_studio("studio " + quoted(short_settings(tmp)) + " --script " + quoted(script), tmp, true);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  expect_panel_and_scene(shot);
  const json s = json::parse(read_text(status));
  EXPECT_EQ(s["run"]["step"], 30);
  EXPECT_EQ(s["error"], "");
  EXPECT_GT(s["frames"]["frames"].get<int>(), 0) << "the window drew frames";
}

TEST(StudioExecutable, TheSameSessionHeadlessThroughOsmesaShowsPanelAndScene) {
  TempFolder tmp;
  const std::string shot = tmp / "headless.png";
  const std::string script = session_script(tmp, "headless.txt", "replan\nrun 0.3\nscreenshot " + shot + "\nquit\n");
  const Exited run = run_studio("studio --headless " + quoted(short_settings(tmp)) + " --script " + quoted(script),
                                tmp, false, "env -u DISPLAY -u WAYLAND_DISPLAY ");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  expect_panel_and_scene(shot);
}

TEST(StudioExecutable, TheMaskAndAWeightChangeThePlanTotals) {
  TempFolder tmp;
  const std::string script = session_script(
      tmp, "totals.txt",
      "replan\nstatus " + tmp / "hybrid.json" + "\nmask pneumatic\nreplan\nstatus " + tmp / "pneumatic.json" +
          "\nmask hybrid\nset Wu 0.1 0.1 1\nreplan\nstatus " + tmp / "heavy.json" + "\nquit\n");
  const Exited run = run_studio("studio --headless " + quoted(short_settings(tmp, 2)) + " --script " + quoted(script), tmp, false);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json hybrid = json::parse(read_text(tmp / "hybrid.json"));
  const json pneumatic = json::parse(read_text(tmp / "pneumatic.json"));
  const json heavy = json::parse(read_text(tmp / "heavy.json"));
  EXPECT_GT(hybrid["plan"]["Um"].get<double>(), 1.0);
  EXPECT_EQ(pneumatic["plan"]["Um"].get<double>(), 0.0) << "masking the motor makes Um zero";
  EXPECT_GT(pneumatic["plan"]["Ua"].get<double>(), 0.0);
  EXPECT_LT(heavy["plan"]["Um"].get<double>(), hybrid["plan"]["Um"].get<double>());
  EXPECT_NE(heavy["plan"]["cost"], hybrid["plan"]["cost"]);
}

TEST(StudioExecutable, SettingsSavedAndLoadedRoundTripExactly) {
  TempFolder tmp;
  const std::string saved = tmp / "saved.json";
  const std::string script = session_script(
      tmp, "roundtrip.txt",
      "preset case2\nset Wu 0.1 0.03333333333333333 1.4285714285714286e-05\nset x0 -0.30000000000000004 0.1 0.125 0 0\n"
      "mode mpc\nset replan_every 3\nparam alpha 87.5\nsave " + saved + "\nset Wu 1 1 1\nmask motor\nload " + saved +
          "\nstatus " + tmp / "status.json" + "\nquit\n");
  const Exited run = run_studio("studio --headless --script " + quoted(script), tmp, false);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Scenario file = load_scenario(saved);
  EXPECT_EQ(file.x0[kTheta], -0.30000000000000004);
  EXPECT_EQ(file.Wu[kValve2], 0.03333333333333333);
  const json status = json::parse(read_text(tmp / "status.json"));
  EXPECT_TRUE(same_scenario(parse_scenario(status["settings"].dump(), "status"), file));
  EXPECT_EQ(status["error"], "");
}

TEST(StudioExecutable, ABadSettingsFileOrMjcfLeavesTheSessionAndShowsTheError) {
  TempFolder tmp;
  write_text(tmp / "bad.json", "{\"horizon_s\": 0.5, \"dt\": }");
  write_text(tmp / "bad.xml", "<mujoco><worldbody><body></mujoco>");
  const std::string script = session_script(
      tmp, "bad.txt",
      "replan\nstatus " + tmp / "before.json" + "\nscreenshot " + tmp / "before.png" + "\nload " + tmp / "bad.json" +
          "\nstatus " + tmp / "after_settings.json" + "\nmodel " + tmp / "bad.xml" + "\nstatus " +
          tmp / "after_model.json" + "\nscreenshot " + tmp / "after.png" + "\nquit\n");
  const Exited run = run_studio("studio --headless " + quoted(short_settings(tmp)) + " --script " + quoted(script), tmp, false);
  ASSERT_EQ(run.exit_code, 0) << "a file error is shown, not fatal: " << run.err;
  const json before = json::parse(read_text(tmp / "before.json"));
  const json settings = json::parse(read_text(tmp / "after_settings.json"));
  const json model = json::parse(read_text(tmp / "after_model.json"));
  EXPECT_NE(settings["error"].get<std::string>().find(tmp / "bad.json"), std::string::npos) << settings["error"];
  EXPECT_NE(model["error"].get<std::string>().find(tmp / "bad.xml"), std::string::npos) << model["error"];
  for (const json* after : {&settings, &model}) {
    EXPECT_EQ((*after)["settings"], before["settings"]) << "the settings are unchanged";
    EXPECT_EQ((*after)["model"], before["model"]) << "the model stays";
    EXPECT_EQ((*after)["plan"], before["plan"]);
  }
  // The error text is in the status bar (the error colour appears only with an error).
  const Region top{4, kStatusTop, kWidth - 4, kHeight - 4};
  EXPECT_EQ(fraction(read_png(tmp / "before.png"), top, error_red), 0.0);
  EXPECT_GT(fraction(read_png(tmp / "after.png"), top, error_red), 0.001);
  expect_panel_and_scene(tmp / "after.png");
}

TEST(StudioExecutable, RecordWritesAnMp4OfTheViewPacedBySimulatedTime) {
  ASSERT_FALSE(find_on_path("ffmpeg").empty()) << "ffmpeg is not installed (scripts/setup.sh installs it)";
  TempFolder tmp;
  const std::string video = tmp / "view.mp4";
  const std::string script = session_script(
      tmp, "record.txt",
      "replan\nrecord " + video + "\nrun 0.5\nrecord stop\nstatus " + tmp / "status.json" + "\nquit\n");
  const Exited run = run_studio("studio --headless " + quoted(short_settings(tmp)) + " --script " + quoted(script), tmp, false);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json status = json::parse(read_text(tmp / "status.json"));
  // One frame per 1/30 s of simulated time from 0 to 0.5 s, as `record` paces them.
  EXPECT_EQ(status["message"], "wrote " + video + " (16 frames)");
  EXPECT_EQ(status["error"], "");
  ASSERT_TRUE(std::filesystem::is_regular_file(video));
  ASSERT_FALSE(find_on_path("ffprobe").empty()) << "ffprobe is not installed (scripts/setup.sh installs ffmpeg)";
  const std::string out = tmp / "probe.txt";
  const std::string command = "ffprobe -v error -count_frames -show_entries stream=width,height,nb_read_frames -of csv=p=0 " +
                              quoted(video) + " > " + quoted(out);
  ASSERT_EQ(std::system(command.c_str()), 0);
  // The 3D view only (1280 - 384 by 473), not the panel.
  EXPECT_EQ(read_text(out), "896," + std::to_string(kViewBottom - kViewBottom % 2) + ",16\n");
}

TEST(StudioExecutable, WithoutADisplayItSaysSoAndNamesTheHeadlessCommand) {
  TempFolder tmp;
  const Exited run = run_studio("studio", tmp, false, "env -u DISPLAY -u WAYLAND_DISPLAY ");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("no display"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("hybrid-studio studio --headless --script"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("xvfb-run"), std::string::npos) << run.err;
}

TEST(StudioExecutable, ABadScriptLineExitsNonZeroNamingTheLine) {
  TempFolder tmp;
  const std::string script = session_script(tmp, "typo.txt", "replan\nrun 0.1\nscreenshoot x.png\n");
  const Exited run = run_studio("studio --headless --script " + quoted(script), tmp, false);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(script + ":3: unknown command \"screenshoot\""), std::string::npos) << run.err;
  const Exited headless_alone = run_studio("studio --headless", tmp, false);
  EXPECT_EQ(headless_alone.exit_code, 1);
  EXPECT_NE(headless_alone.err.find("--headless needs --script"), std::string::npos) << headless_alone.err;
}

}  // namespace
}  // namespace has::studio
