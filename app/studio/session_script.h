// A scripted studio session: a small text file of commands, one a line, that drives the
// studio exactly as the panel and the keys would (tests, the screenshots in docs/, FPS
// measurements). `#` starts a comment. Paths are relative to the working directory.
//
//   preset case1|case2          x0 of the paper's Case 1 or Case 2
//   set KEY VALUE...            any scenario key: `set Wu 0.1 0.1 0.0001`, `set dt 0.005`,
//                               `set actuators motor`, `set disturbance {"kind": "impulse",
//                               "time_s": 0.5, "torque": 3}` (numbers, a word, or JSON)
//   mask motor|pneumatic|hybrid the actuator set
//   mode open_loop|feedback|mpc the run mode
//   param NAME VALUE|reset      a Table I parameter of the simulated plant
//   planner escape|auto|plant on|off, planner iterations N
//   replan                      post the plan request and wait for the plan
//   compare                     plan the three actuator sets and wait for them
//   compare loop|stop           re-plan them whenever they are done (a planner load)
//   wait                        wait for every outstanding plan
//   run SECONDS                 simulate deterministically (waits for every MPC re-plan)
//   play SECONDS                run in real time for SECONDS of wall time (frames drawn)
//   await FILE                  run in real time until FILE exists (at most 60 s): the
//                               cue from a test that drives the window from outside
//   throttle MS                 every frame of the window takes MS longer (a slow
//                               machine, as when keys were lost); 0 ends it
//   push TORQUE SECONDS         push the joint, as a Ctrl-drag would
//   pause | resume | reset | step [N] | speed X | loop on|off
//   camera AZIMUTH ELEVATION DISTANCE
//   show plots|ghosts|trace|overlay on|off   (view elements)
//   show plan|run|task|cost|plant|disturbance|files|view on|off   (open a panel section)
//   click X Y | click NAME...   a left click at (X, Y) logical pixels, or on the control
//                               the panel drew under NAME (`status` lists them: "Record");
//                               `click ctrl+NAME` holds Ctrl (a slider then takes typing)
//   drag SECONDS NAME...        hold the left button on the control NAME and sweep the
//                               mouse across it and back (2 s a sweep) for SECONDS of
//                               wall time, frames drawn and counted as in `play` (a
//                               slider dragged by hand: the frame rate while dragging)
//   key CHORD                   a key as typed: backspace, enter, escape, tab, ctrl+a, f1
//   type TEXT...                text typed into the focused field, one key at a time
//   compare on|off              keep the overlay of the three sets planned (as the panel)
//   screenshot FILE.png | record FILE.mp4 | record stop
//   save FILE.json | load FILE.json | model FILE.xml | status FILE.json
//   save_session FILE.json | load_session FILE.json   the whole session (session_file.h)
//   export FILE.csv             the trial so far as CSV
//   quit
//
// A line the studio cannot understand (unknown command, wrong arguments, a value the
// settings refuse) is a ScriptError naming the line: the script stops. A file that
// fails to load or write is not: it shows in the session's error(), as in the panel,
// and the script goes on (so a test can check what the user would see).
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/studio/session.h"

namespace has::studio {

class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ScriptCommand {
  int line = 0;
  std::vector<std::string> words;  // words[0] is the command
};

// Splits and checks every line (command names and argument counts); throws ScriptError
// as `SOURCE:LINE: message`.
std::vector<ScriptCommand> parse_script(const std::string& text, const std::string& source);
std::vector<ScriptCommand> load_script(const std::string& path);

// What a script needs from the driver that owns the pictures (window or headless).
class ScriptHost {
 public:
  virtual ~ScriptHost() = default;
  // A PNG of the studio as it is now; a failure goes to the session's error().
  virtual void screenshot(const std::string& path) = 0;
  virtual void record_start(const std::string& path) = 0;
  virtual void record_stop() = 0;
  // True while a request above is still being carried out (a window captures at its next
  // frame); the script waits.
  virtual bool busy() const { return false; }
  // Lockstep runs advance at most this many steps per tick, then call lockstep_advanced()
  // (a headless recording takes its frames there).
  virtual int lockstep_chunk() const { return 1 << 20; }
  virtual void lockstep_advanced() {}
  virtual void begin_play() {}                                  // `play` starts: measure
  virtual nlohmann::json frame_stats() const { return nullptr; }
  // `show NAME on|off`; false for a name the host does not know.
  virtual bool show(const std::string& name, bool on) = 0;
  virtual void camera(double azimuth, double elevation, double distance) = 0;
  // Input as the user gives it, through the same path as the window's events: a click
  // of the left button at (x, y) logical pixels from the top left; the centre of a
  // control the panel drew last (nullopt: no control of that name is on screen); a
  // key chord ("backspace", "ctrl+a", "f1"; false for a name the host does not know);
  // text typed key by key.
  virtual void click(double, double) {}
  virtual std::optional<std::pair<double, double>> locate(const std::string&) { return std::nullopt; }
  // A drag of the control NAME for `seconds` (false: no control of that name on screen).
  virtual bool drag(const std::string&, double) { return false; }
  virtual bool key(const std::string&) { return false; }
  virtual void type(const std::string&) {}
  virtual void throttle(double) {}
  // The whole session (session_file.h); a failure goes to the session's error().
  virtual void save_session(const std::string&) {}
  virtual void load_session(const std::string&) {}
  // Where the named controls are (for `status`): {"NAME": [x0, y0, x1, y1], ...}.
  virtual nlohmann::json layout() { return nullptr; }
};

class ScriptRunner {
 public:
  ScriptRunner(std::vector<ScriptCommand> commands, std::string source);

  enum class State { kWaiting, kDone };
  // Carries out commands until one has to wait (for the planner, simulated or wall
  // time, or the host) or the script ends (or quits). Throws ScriptError.
  State tick(StudioSession& session, ScriptHost& host);
  // A `play` is running: the driver advances the session in real time and draws frames.
  bool realtime() const { return play_until_.has_value(); }  // `play`, `drag`, `await`
  // Lockstep: the session is waiting for a planner (a driver without frames may block).
  bool waiting_for_planner() const { return waiting_for_planner_; }
  std::size_t position() const { return next_; }
  bool quit_requested() const { return quit_; }

 private:
  void begin(const ScriptCommand& c, StudioSession& s, ScriptHost& host);
  bool finished(const ScriptCommand& c, StudioSession& s, ScriptHost& host);
  [[noreturn]] void fail(const ScriptCommand& c, const std::string& message) const;

  std::vector<ScriptCommand> commands_;
  std::string source_;
  std::size_t next_ = 0;
  bool started_ = false;  // commands_[next_] has begun
  bool quit_ = false;
  bool waiting_for_planner_ = false;
  long steps_left_ = 0;
  std::optional<double> run_seconds_;
  std::optional<std::chrono::steady_clock::time_point> play_until_;
  std::string await_path_;  // `await`: play_until_ is its deadline
};

}  // namespace has::studio
