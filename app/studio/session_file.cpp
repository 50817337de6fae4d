#include "app/studio/session_file.h"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "app/studio/session.h"
#include "scenario/scenario_json.h"

namespace has::studio {
namespace {

using nlohmann::json;

// Reads one section strictly: every key known, each of the expected type.
class Reader {
 public:
  Reader(const json& object, std::string source, std::string section)
      : object_(object), source_(std::move(source)), section_(std::move(section)) {
    if (!object_.is_object()) fail("", "expected an object");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const std::string field = section_ + (key.empty() || section_.empty() ? "" : ".") + key;
    throw ScenarioError(source_ + ": field \"" + field + "\": " + what);
  }
  void boolean(const char* key, bool* out) {
    if (const json* v = find(key)) {
      if (!v->is_boolean()) fail(key, "expected true or false");
      *out = v->get<bool>();
    }
  }
  void number(const char* key, double* out, double lo, double hi) {
    if (const json* v = find(key)) {
      if (!v->is_number() || !std::isfinite(v->get<double>())) fail(key, "expected a finite number");
      const double x = v->get<double>();
      if (x < lo || x > hi) fail(key, "expected a number in [" + json(lo).dump() + ", " + json(hi).dump() + "]");
      *out = x;
    }
  }
  void integer(const char* key, int* out, int lo, int hi) {
    double x = *out;
    number(key, &x, lo, hi);
    if (x != std::floor(x)) fail(key, "expected a whole number");
    *out = static_cast<int>(x);
  }
  void known(const char* key) { read_.insert(key); }  // a section read on its own
  // After every read: no key the file has and the reader did not ask for.
  void done() const {
    for (const auto& item : object_.items())
      if (!read_.count(item.key())) fail(item.key(), "unknown key");
  }

 private:
  const json* find(const char* key) {
    read_.insert(key);
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  const json& object_;
  std::string source_, section_;
  std::set<std::string> read_;
};

}  // namespace

std::string session_file_json(const SessionFile& s) {
  const CameraPose& c = s.camera;
  const json out = {
      {"studio_session", kSessionFileVersion},
      {"scenario", json::parse(scenario_to_json(s.scenario))},
      {"planner",
       {{"escape", s.planner.escape},
        {"max_iterations", s.planner.max_iterations},
        {"auto_replan", s.planner.auto_replan},
        {"plan_with_plant", s.planner.plan_with_plant}}},
      {"run", {{"speed", s.speed}, {"loop", s.loop}, {"paused", s.paused}}},
      {"view",
       {{"ghosts", s.view.ghosts},
        {"trace", s.view.trace},
        {"overlay", s.view.overlay},
        {"plots", s.show_plots},
        {"panel", s.show_panel},
        {"overlay_sets", s.overlay_sets}}},
      {"camera",
       {{"camera", c.camera},
        {"azimuth", c.azimuth},
        {"elevation", c.elevation},
        {"distance", c.distance},
        {"lookat", {c.lookat[0], c.lookat[1], c.lookat[2]}}}}};
  return out.dump(2) + "\n";
}

SessionFile parse_session_file(const std::string& text, const std::string& source) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) throw ScenarioError(source + ": malformed JSON");
  Reader top(j, source, "");
  int version = -1;
  top.integer("studio_session", &version, -1, 1000000);
  if (version != kSessionFileVersion)
    top.fail("studio_session", version < 0 ? "missing: not a studio session file"
                                           : "version " + std::to_string(version) + " is not supported (this studio reads " +
                                                 std::to_string(kSessionFileVersion) + ")");
  SessionFile s;
  const auto section = [&](const char* name) -> const json& {
    static const json empty = json::object();
    const auto it = j.find(name);
    return it == j.end() ? empty : *it;
  };
  // The scenario through its own strict reader, so its messages name its fields.
  top.known("scenario");
  if (!j.contains("scenario")) top.fail("scenario", "missing (the settings of the session)");
  s.scenario = parse_scenario(section("scenario").dump(), source + ": scenario");

  Reader planner(section("planner"), source, "planner");
  planner.boolean("escape", &s.planner.escape);
  planner.integer("max_iterations", &s.planner.max_iterations, 1, 100000);
  planner.boolean("auto_replan", &s.planner.auto_replan);
  planner.boolean("plan_with_plant", &s.planner.plan_with_plant);
  planner.done();

  Reader run(section("run"), source, "run");
  run.number("speed", &s.speed, kMinSpeed, kMaxSpeed);
  run.boolean("loop", &s.loop);
  run.boolean("paused", &s.paused);
  run.done();

  Reader view(section("view"), source, "view");
  view.boolean("ghosts", &s.view.ghosts);
  view.boolean("trace", &s.view.trace);
  view.boolean("overlay", &s.view.overlay);
  view.boolean("plots", &s.show_plots);
  view.boolean("panel", &s.show_panel);
  view.boolean("overlay_sets", &s.overlay_sets);
  view.done();

  Reader camera(section("camera"), source, "camera");
  camera.integer("camera", &s.camera.camera, -1, 1000);
  camera.number("azimuth", &s.camera.azimuth, -1e6, 1e6);
  camera.number("elevation", &s.camera.elevation, -90.0, 90.0);
  camera.number("distance", &s.camera.distance, 0.1, 1e3);
  if (const auto it = section("camera").find("lookat"); it != section("camera").end()) {
    if (!it->is_array() || it->size() != 3) camera.fail("lookat", "expected an array of 3 numbers");
    for (int k = 0; k < 3; ++k) {
      if (!(*it)[k].is_number() || !std::isfinite((*it)[k].get<double>())) camera.fail("lookat", "expected finite numbers");
      s.camera.lookat[k] = (*it)[k].get<double>();
    }
  }
  camera.known("lookat");
  camera.done();
  for (const char* name : {"planner", "run", "view", "camera"}) top.known(name);
  top.done();
  return s;
}

}  // namespace has::studio
