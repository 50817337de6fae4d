#include "app/studio/session_script.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "app/output_files.h"
#include "app/studio/session_status.h"
#include "scenario/scenario_json.h"

namespace has::studio {
namespace {

using nlohmann::json;

struct Arity {
  int min, max;  // arguments after the command word
};

const std::map<std::string, Arity>& commands() {
  static const std::map<std::string, Arity> table = {
      {"preset", {1, 1}},  {"set", {2, 1000}},   {"mask", {1, 1}},    {"mode", {1, 1}},
      {"param", {2, 2}},   {"planner", {2, 2}},  {"replan", {0, 0}},  {"compare", {0, 1}},
      {"wait", {0, 0}},    {"run", {1, 1}},      {"play", {1, 1}},    {"push", {2, 2}},
      {"pause", {0, 0}},   {"resume", {0, 0}},   {"reset", {0, 0}},   {"step", {0, 1}},
      {"speed", {1, 1}},   {"loop", {1, 1}},     {"camera", {3, 3}},  {"show", {2, 2}},
      {"screenshot", {1, 1}}, {"record", {1, 1}}, {"save", {1, 1}},   {"load", {1, 1}},
      {"model", {1, 1}},   {"status", {1, 1}},   {"quit", {0, 0}},    {"click", {1, 100}},
      {"key", {1, 1}},     {"type", {1, 1000}},  {"await", {1, 1}},   {"throttle", {1, 1}},
      {"save_session", {1, 1}}, {"load_session", {1, 1}}, {"export", {1, 1}},
      {"drag", {2, 100}}};
  return table;
}

std::string known_commands() {
  std::string names;
  for (const auto& [name, arity] : commands()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

std::optional<double> number(const std::string& word) {
  double v = 0.0;
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<bool> on_off(const std::string& word) {
  if (word == "on") return true;
  if (word == "off") return false;
  return std::nullopt;
}

std::string speed_range_text() {
  char text[64];
  std::snprintf(text, sizeof text, "[%g, %g]", kMinSpeed, kMaxSpeed);
  return text;
}

std::string rest_of(const ScriptCommand& c, std::size_t from) {
  std::string text;
  for (std::size_t k = from; k < c.words.size(); ++k) text += (k > from ? " " : "") + c.words[k];
  return text;
}

}  // namespace

std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& source) {
  std::vector<ScriptCommand> out;
  std::istringstream lines(text);
  std::string line;
  int number_of_line = 0;
  while (std::getline(lines, line)) {
    ++number_of_line;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    ScriptCommand c;
    c.line = number_of_line;
    std::istringstream words(line);
    for (std::string w; words >> w;) c.words.push_back(w);
    if (c.words.empty()) continue;
    const auto it = commands().find(c.words[0]);
    const std::string where = source + ":" + std::to_string(c.line) + ": ";
    if (it == commands().end())
      throw ScriptError(where + "unknown command \"" + c.words[0] + "\"; known: " + known_commands());
    const int args = static_cast<int>(c.words.size()) - 1;
    if (args < it->second.min || args > it->second.max)
      throw ScriptError(where + "\"" + c.words[0] + "\" takes " +
                        (it->second.min == it->second.max
                             ? std::to_string(it->second.min)
                             : "at least " + std::to_string(it->second.min)) +
                        " argument(s), got " + std::to_string(args));
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<ScriptCommand> load_script(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScriptError(path + ": cannot open the script");
  std::stringstream text;
  text << in.rdbuf();
  return parse_script(text.str(), path);
}

ScriptRunner::ScriptRunner(std::vector<ScriptCommand> commands, std::string source)
    : commands_(std::move(commands)), source_(std::move(source)) {}

void ScriptRunner::fail(const ScriptCommand& c, const std::string& message) const {
  throw ScriptError(source_ + ":" + std::to_string(c.line) + ": " + c.words[0] + ": " + message);
}

ScriptRunner::State ScriptRunner::tick(StudioSession& session, ScriptHost& host) {
  session.poll();
  waiting_for_planner_ = false;
  while (next_ < commands_.size() && !quit_) {
    const ScriptCommand& c = commands_[next_];
    if (!started_) {
      begin(c, session, host);
      started_ = true;
    }
    if (!finished(c, session, host)) return State::kWaiting;
    ++next_;
    started_ = false;
  }
  return State::kDone;
}

// Settings edits go through the scenario's own JSON reader, so a script can set every
// key a file can hold and gets the same validation and messages.
namespace {

Scenario with_key(const Scenario& s, const std::string& key, const json& value) {
  json j = json::parse(scenario_to_json(s));
  if (!j.contains(key)) throw ScenarioError("unknown key \"" + key + "\"");
  j[key] = value;
  return parse_scenario(j.dump(), "set " + key);
}

json value_of(const ScriptCommand& c) {
  const std::string text = rest_of(c, 2);
  if (json v = json::parse(text, nullptr, false); !v.is_discarded()) return v;
  json numbers = json::array();
  for (std::size_t k = 2; k < c.words.size(); ++k) {
    const auto v = number(c.words[k]);
    if (!v) return c.words.size() == 3 ? json(c.words[2]) : json();
    numbers.push_back(*v);
  }
  return numbers;
}

}  // namespace

void ScriptRunner::begin(const ScriptCommand& c, StudioSession& s, ScriptHost& host) {
  const std::string& cmd = c.words[0];
  const auto arg = [&](std::size_t k) -> const std::string& { return c.words[k]; };
  const auto num = [&](std::size_t k) {
    const auto v = number(arg(k));
    if (!v) fail(c, "\"" + arg(k) + "\" is not a number");
    return *v;
  };
  const auto apply = [&](const Scenario& next) {
    if (!s.apply(next)) fail(c, s.error());
  };
  const auto set_key = [&](const std::string& key, const json& value) {
    try {
      apply(with_key(s.settings(), key, value));
    } catch (const ScenarioError& e) {
      fail(c, e.what());
    }
  };

  if (cmd == "preset") {
    if (arg(1) != "case1" && arg(1) != "case2") fail(c, "expected case1 or case2");
    Scenario next = s.settings();
    next.x0 = paper_case(arg(1) == "case1" ? 1 : 2).x0;
    if (next.name.empty() || next.name == "case1" || next.name == "case2") next.name = arg(1);
    apply(next);
  } else if (cmd == "set") {
    const json value = value_of(c);
    if (value.is_null()) fail(c, "expected numbers, one word or JSON after the key");
    set_key(arg(1), value);
  } else if (cmd == "mask") {
    set_key("actuators", arg(1));
  } else if (cmd == "mode") {
    set_key("run_mode", arg(1));
  } else if (cmd == "param") {
    Scenario next = s.settings();
    auto& plant = next.run.plant;
    std::erase_if(plant, [&](const auto& entry) { return entry.first == arg(1); });
    if (arg(2) != "reset") plant.emplace_back(arg(1), num(2));
    apply(next);
  } else if (cmd == "planner") {
    PlannerOptions o = s.planner_options();
    if (arg(1) == "iterations") {
      const double n = num(2);
      if (n < 1 || n != std::floor(n)) fail(c, "iterations must be a whole number >= 1");
      o.max_iterations = static_cast<int>(n);
    } else {
      const auto flag = on_off(arg(2));
      if (!flag) fail(c, "expected on or off");
      if (arg(1) == "escape") o.escape = *flag;
      else if (arg(1) == "auto") o.auto_replan = *flag;
      else if (arg(1) == "plant") o.plan_with_plant = *flag;
      else fail(c, "expected escape, auto, plant or iterations");
    }
    s.set_planner_options(o);
  } else if (cmd == "replan") {
    s.replan();
  } else if (cmd == "compare") {
    if (c.words.size() == 1) s.compare();
    else if (arg(1) == "loop") s.compare_continuously = true;
    else if (arg(1) == "stop") s.compare_continuously = false;
    else if (arg(1) == "on") s.set_overlay_sets(true);
    else if (arg(1) == "off") s.set_overlay_sets(false);
    else fail(c, "expected nothing (plan once and wait), loop, stop, on or off");
  } else if (cmd == "run") {
    const double seconds = num(1);
    if (seconds < 0) fail(c, "the time must be >= 0");
    run_seconds_ = seconds;  // to steps once the plan is there: the trial's dt is the plan's
  } else if (cmd == "play") {
    const double seconds = num(1);
    if (seconds < 0) fail(c, "the time must be >= 0");
    host.begin_play();
    play_until_ = std::chrono::steady_clock::now() +
                  std::chrono::microseconds(static_cast<long>(std::lround(seconds * 1e6)));
  } else if (cmd == "await") {
    host.begin_play();
    await_path_ = arg(1);
    play_until_ = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  } else if (cmd == "throttle") {
    const double ms = num(1);
    if (ms < 0 || ms > 2000) fail(c, "expected 0 to 2000 ms");
    host.throttle(ms);
  } else if (cmd == "push") {
    if (!s.sim().started()) fail(c, "no trial is running yet (replan first)");
    s.sim().push(num(1), num(2));
  } else if (cmd == "pause") {
    s.paused = true;
  } else if (cmd == "resume") {
    s.paused = false;
  } else if (cmd == "reset") {
    s.reset();
  } else if (cmd == "step") {
    const double n = c.words.size() > 1 ? num(1) : 1.0;
    if (n < 0 || n != std::floor(n)) fail(c, "expected a whole number of steps");
    steps_left_ = static_cast<long>(n);
  } else if (cmd == "speed") {
    const double v = num(1);
    if (!(v >= kMinSpeed && v <= kMaxSpeed))
      fail(c, "the speed must be within " + speed_range_text());
    s.speed = v;
  } else if (cmd == "loop") {
    const auto flag = on_off(arg(1));
    if (!flag) fail(c, "expected on or off");
    s.loop = *flag;
  } else if (cmd == "camera") {
    host.camera(num(1), num(2), num(3));
  } else if (cmd == "show") {
    const auto flag = on_off(arg(2));
    if (!flag) fail(c, "expected on or off");
    if (!host.show(arg(1), *flag)) fail(c, "unknown view element \"" + arg(1) + "\"");
  } else if (cmd == "click") {
    const auto x = number(arg(1));
    if (x && c.words.size() == 3) {
      host.click(*x, num(2));
    } else {
      const auto at = host.locate(rest_of(c, 1));
      if (!at) fail(c, "no control \"" + rest_of(c, 1) + "\" on screen (`status` lists the layout)");
      host.click(at->first, at->second);
    }
  } else if (cmd == "drag") {
    const double seconds = num(1);
    if (!(seconds > 0 && seconds <= 600)) fail(c, "the time must be in (0, 600] s");
    host.begin_play();
    if (!host.drag(rest_of(c, 2), seconds))
      fail(c, "no control \"" + rest_of(c, 2) + "\" on screen (`status` lists the layout)");
    play_until_ = std::chrono::steady_clock::now() +
                  std::chrono::microseconds(static_cast<long>(std::lround(seconds * 1e6)));
  } else if (cmd == "key") {
    if (!host.key(arg(1))) fail(c, "unknown key \"" + arg(1) + "\"");
  } else if (cmd == "type") {
    host.type(rest_of(c, 1));
  } else if (cmd == "screenshot") {
    host.screenshot(arg(1));
  } else if (cmd == "record") {
    if (arg(1) == "stop") host.record_stop();
    else host.record_start(arg(1));
  } else if (cmd == "save") {
    s.save_settings(arg(1));
  } else if (cmd == "load") {
    s.load_settings(arg(1));
  } else if (cmd == "save_session") {
    host.save_session(arg(1));
  } else if (cmd == "load_session") {
    host.load_session(arg(1));
  } else if (cmd == "export") {
    s.export_trial_csv(arg(1));
  } else if (cmd == "model") {
    s.open_model(arg(1));
  } else if (cmd == "status") {
    json status = session_status(s);
    status["frames"] = host.frame_stats();
    status["layout"] = host.layout();
    status["script"] = {{"source", source_}, {"line", c.line}};
    try {
      write_file_atomically(arg(1), status.dump(2) + "\n");
    } catch (const std::exception& e) {
      fail(c, e.what());
    }
  } else if (cmd == "quit") {
    quit_ = true;
  }
}

bool ScriptRunner::finished(const ScriptCommand& c, StudioSession& s, ScriptHost& host) {
  const std::string& cmd = c.words[0];
  if (host.busy()) return false;
  if (cmd == "compare" && c.words.size() > 1) return true;  // loop / stop: nothing to wait for
  if (cmd == "replan" || cmd == "wait" || cmd == "compare") {
    const bool compare_done = !s.comparison().requested() || s.comparison().complete();
    const bool done = !s.plan_pending() && (cmd == "replan" || compare_done);
    waiting_for_planner_ = !done;
    return done;
  }
  if (cmd == "run" || cmd == "step") {
    // A run starts once the newest plan is in, so a trial restart cannot cut it short.
    if (s.plan_pending() || !s.sim().started()) {
      waiting_for_planner_ = true;
      return false;
    }
    if (run_seconds_) {
      steps_left_ = std::lround(*run_seconds_ / s.sim().dt());
      run_seconds_.reset();
    }
    // One chunk per tick, so a window draws frames in between.
    if (steps_left_ > 0) {
      const int chunk = static_cast<int>(std::min<long>(steps_left_, host.lockstep_chunk()));
      steps_left_ -= s.lockstep(chunk);
      host.lockstep_advanced();
      waiting_for_planner_ = s.sim().waiting_for().has_value();
    }
    return steps_left_ <= 0;
  }
  if (cmd == "play" || cmd == "drag") {
    // A drag ends with its release frame.
    if (std::chrono::steady_clock::now() < *play_until_ || (cmd == "drag" && host.busy())) return false;
    play_until_.reset();
    return true;
  }
  if (cmd == "await") {
    std::error_code ignored;
    if (std::filesystem::exists(await_path_, ignored)) {
      play_until_.reset();
      return true;
    }
    if (std::chrono::steady_clock::now() < *play_until_) return false;
    play_until_.reset();
    fail(c, await_path_ + " did not appear within 60 s");
  }
  return true;
}

}  // namespace has::studio
