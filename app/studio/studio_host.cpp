#include "app/studio/studio_host.h"


#include <algorithm>
#include <cmath>
#include <exception>

#include <cctype>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <cfloat>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/output_files.h"
#include "app/studio/key_chord.h"
#include "app/studio/session_file.h"
#include "app/studio/numbered_path.h"
#include "render/image_io.h"

namespace has::studio {

namespace {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(absolute_path(path) + ": cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The q-quantile of the frame times by the nearest rank (0 without frames).
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  const std::size_t k = std::clamp<std::size_t>(rank, 1, v.size()) - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

nlohmann::json FrameStats::to_json() const {
  return {{"frames", frames},
          {"seconds", seconds},
          {"fps", seconds > 0.0 ? (frames - 1) / seconds : 0.0},
          {"worst_frame_ms", worst_frame_ms},
          {"p50_ms", percentile(frame_ms, 0.50)},
          {"p99_ms", percentile(frame_ms, 0.99)}};
}

StudioHost::StudioHost(StudioSession& session, StudioUi& ui, bool immediate,
                       std::function<void()> new_frame, std::function<void(KeyAction)> window_action)
    : session_(session), ui_(ui), immediate_(immediate), new_frame_(std::move(new_frame)),
      window_action_(std::move(window_action)) {}

StudioHost::~StudioHost() = default;

double StudioHost::fps() const { return fps_; }

void StudioHost::count_frame() {
  const Clock::time_point now = Clock::now();
  if (last_frame_) {
    const double ms = std::chrono::duration<double, std::milli>(now - *last_frame_).count();
    play_stats_.seconds += ms / 1000.0;
    play_stats_.worst_frame_ms = std::max(play_stats_.worst_frame_ms, ms);
    play_stats_.frame_ms.push_back(ms);
  }
  ++play_stats_.frames;
  last_frame_ = now;
  ++fps_frames_;
  const double since = std::chrono::duration<double>(now - fps_since_).count();
  if (since >= 1.0) {
    fps_ = fps_frames_ / since;
    fps_frames_ = 0;
    fps_since_ = now;
  }
}

void StudioHost::draw_frame(int fb_width, int fb_height) {
  fb_width_ = fb_width;
  fb_height_ = fb_height;
  PanelState& state = ui_.state();
  state.fps = fps_;
  state.offscreen = immediate_;
  state.recording = recorder_.active();
  state.recording_text = recorder_.status_text();
  if (throttle_ms_ > 0.0 && !immediate_)
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(throttle_ms_ * 1000.0)));
  if (new_frame_) new_frame_();
  feed_input();
  const PanelRequests requests = ui_.draw(session_, fb_width, fb_height);
  count_frame();

  if (record_) {
    start_recording(*record_);
    record_.reset();
  }
  if (shot_ && --shot_frames_left_ <= 0) {
    capture(*shot_);
    shot_.reset();
  }
  if (recorder_.active() && session_.sim().started()) {
    const int due = recorder_.frames_due(session_.sim().time());
    if (due > 0) {
      const mjrRect v = ui_.view_rect();
      try {
        recorder_.add(ui_.read_region({v.left, v.bottom, recorder_.width(), recorder_.height()}), due);
      } catch (const std::exception& e) {
        recorder_.abort();
        session_.set_error(std::string("recording stopped: ") + e.what());
      }
    }
  }
  // The panel's requests are carried out at the next frame, like the keys'.
  if (requests.save_session) save_session(*requests.save_session);
  if (requests.load_session) load_session(*requests.load_session);
  if (requests.screenshot) screenshot(*requests.screenshot);
  if (requests.record_start) record_start(*requests.record_start);
  if (requests.record_stop) record_stop();
}

void StudioHost::feed_input() {
  ImGuiIO& io = ImGui::GetIO();
  if (click_) {
    // A scripted click over four frames, as a hand would: hover, press, release, away.
    Click& c = *click_;
    io.MousePos = c.frame < 3 ? ImVec2(static_cast<float>(c.x), static_cast<float>(c.y)) : ImVec2(-FLT_MAX, -FLT_MAX);
    io.MouseDown[0] = c.frame == 1;
    if (c.ctrl) {
      io.KeysDown[GLFW_KEY_LEFT_CONTROL] = c.frame < 3;
      io.KeyCtrl = c.frame < 3;
    }
    if (++c.frame > 3) click_.reset();
  }
  if (drag_) {
    Drag& d = *drag_;
    const auto now = std::chrono::steady_clock::now();
    const double t = std::chrono::duration<double>(now - d.begin).count();
    const double phase = std::fmod(t, 2.0) / 2.0;  // 0 .. 1: there and back
    const double along = 0.5 + 0.5 * std::sin(2.0 * std::numbers::pi * phase);
    if (d.released) {
      io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
      io.MouseDown[0] = false;
      drag_.reset();
    } else {
      io.MousePos = ImVec2(static_cast<float>(d.x0 + (d.x1 - d.x0) * along), static_cast<float>(d.y));
      io.MouseDown[0] = now < d.until;
      d.released = !io.MouseDown[0];
    }
  }
  // The studio's keys only when ImGui does not want them (a text field is being typed in).
  const bool imgui_keys = io.WantCaptureKeyboard || ImGui::IsAnyItemActive();
  for (const KeyEvent& press : input_.feed(io)) {
    if (imgui_keys) continue;
    if (const Binding* b = binding_for(press.key, press.mods)) run(b->action);
  }
}

void StudioHost::run(KeyAction action) {
  StudioSession& s = session_;
  PanelState& state = ui_.state();
  switch (action) {
    case KeyAction::kPause: s.paused = !s.paused; break;
    case KeyAction::kReset: s.reset(); break;
    case KeyAction::kStep:
      if (s.paused) s.step_once();
      break;
    case KeyAction::kReplan: s.replan(); break;
    case KeyAction::kFaster: s.faster(); break;
    case KeyAction::kSlower: s.slower(); break;
    case KeyAction::kScreenshot: screenshot(next_numbered_path(state.screenshot_path)); break;
    case KeyAction::kHelp: state.show_help = !state.show_help; break;
    case KeyAction::kTogglePanel: state.show_panel = !state.show_panel; break;
    case KeyAction::kTogglePlots: state.show_plots = !state.show_plots; break;
    case KeyAction::kClearSelection:
      ui_.view().clear_selection();
      state.show_help = false;
      break;
    case KeyAction::kPreviousCamera: ui_.view().cycle_camera(-1); break;
    case KeyAction::kNextCamera: ui_.view().cycle_camera(+1); break;
    case KeyAction::kReloadModel: s.open_model(s.model_path()); break;
    case KeyAction::kQuit:
    case KeyAction::kFullscreen:
      if (window_action_) window_action_(action);
      break;
    case KeyAction::kNone: break;
  }
}

void StudioHost::fresh_layout() {
  // Headless frames are drawn on demand: draw one, so the layout is the current one.
  if (immediate_ && !busy()) draw_frame(fb_width_, fb_height_);
}

void StudioHost::drain() {
  if (!immediate_) return;
  while (busy()) draw_frame(fb_width_, fb_height_);
}

void StudioHost::click(double x, double y) {
  click_ = Click{x, y, next_click_ctrl_, 0};
  next_click_ctrl_ = false;
  drain();
}

std::optional<std::pair<double, double>> StudioHost::locate(const std::string& target) {
  const bool ctrl = target.rfind("ctrl+", 0) == 0;
  const std::string name = ctrl ? target.substr(5) : target;
  next_click_ctrl_ = ctrl;
  fresh_layout();
  const auto& layout = ui_.state().layout;
  const auto it = layout.find(name);
  if (it == layout.end()) return std::nullopt;
  const LayoutRect& r = it->second;
  const double x = 0.5 * (r.x0 + r.x1), y = 0.5 * (r.y0 + r.y1);
  // Only a control the user could click: inside the panel's window as it is scrolled.
  const auto panel = layout.find("panel");
  if (panel == layout.end() || x < panel->second.x0 || x > panel->second.x1 || y < panel->second.y0 ||
      y > panel->second.y1)
    return std::nullopt;
  return std::make_pair(x, y);
}

bool StudioHost::drag(const std::string& name, double seconds) {
  if (name.rfind("ctrl+", 0) == 0 || !locate(name)) return false;
  const LayoutRect& r = ui_.state().layout.at(name);
  const auto now = std::chrono::steady_clock::now();
  // Starts (and so presses) at the centre; stays 4 px inside the control's ends.
  drag_ = Drag{r.x0 + 4.0, r.x1 - 4.0, 0.5 * (r.y0 + r.y1), now,
               now + std::chrono::microseconds(static_cast<long>(std::lround(seconds * 1e6)))};
  return true;
}

bool StudioHost::key(const std::string& chord) {
  const std::optional<KeyChord> k = parse_chord(chord);
  if (!k) return false;
  for (const int modifier : k->modifiers) input_.push_key(modifier, true, 0);
  input_.push_key(k->key, true, k->mods);
  input_.push_key(k->key, false, k->mods);
  for (auto m = k->modifiers.rbegin(); m != k->modifiers.rend(); ++m) input_.push_key(*m, false, 0);
  drain();
  return true;
}

void StudioHost::type(const std::string& text) {
  for (const char ch : text) {
    // As a keyboard sends it: the key, its character, the key's release.
    const std::optional<KeyChord> k = parse_chord(std::string(1, static_cast<char>(std::tolower(ch))));
    const int key = k ? k->key : 0;
    if (key) input_.push_key(key, true, 0);
    input_.push_char(static_cast<unsigned char>(ch));
    if (key) input_.push_key(key, false, 0);
  }
  drain();
}

nlohmann::json StudioHost::layout() {
  fresh_layout();
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, r] : ui_.state().layout) out[name] = {r.x0, r.y0, r.x1, r.y1};
  const StudioLayout& l = ui_.layout();
  for (const auto& [name, r] : {std::pair{"@view", l.view}, {"@plots", l.plots}, {"@status", l.status}})
    out[name] = {r.x0, r.y0, r.x1, r.y1};
  const PanelState& state = ui_.state();
  const CameraPose pose = ui_.view().camera_pose();
  out["@shown"] = {{"panel", state.show_panel},      {"plots", state.show_plots}, {"help", state.show_help},
                   {"camera", state.camera_name},    {"selected", state.selected}, {"ghosts", state.view.ghosts},
                   {"trace", state.view.trace},      {"overlay", state.view.overlay},
                   {"camera_pose", {pose.azimuth, pose.elevation, pose.distance}}};
  return out;
}

void StudioHost::save_session(const std::string& path) {
  const PanelState& state = ui_.state();
  SessionFile f;
  f.scenario = session_.settings();
  f.planner = session_.planner_options();
  f.speed = session_.speed;
  f.loop = session_.loop;
  f.paused = session_.paused;
  f.view = state.view;
  f.show_plots = state.show_plots;
  f.show_panel = state.show_panel;
  f.overlay_sets = session_.overlay_sets;
  f.camera = ui_.view().camera_pose();
  try {
    write_file_atomically(path, session_file_json(f));
  } catch (const std::exception& e) {
    session_.set_error(std::string("session not saved: ") + e.what());
    return;
  }
  remember_file(ui_.state(), path, true);
  session_.set_message("saved the session " + absolute_path(path));
}

void StudioHost::load_session(const std::string& path) {
  SessionFile f;
  try {
    f = parse_session_file(read_text_file(path), absolute_path(path));
  } catch (const std::exception& e) {
    session_.set_error(std::string("session not loaded (nothing changed): ") + e.what());
    return;
  }
  // The settings first: if they are refused, nothing else changes either.
  if (!session_.apply(f.scenario)) {
    session_.set_error("session " + absolute_path(path) + " not loaded (nothing changed): " + session_.error());
    return;
  }
  session_.set_planner_options(f.planner);
  session_.speed = f.speed;
  session_.loop = f.loop;
  session_.paused = f.paused;
  session_.set_overlay_sets(f.overlay_sets);
  PanelState& state = ui_.state();
  state.view = f.view;
  state.show_plots = f.show_plots;
  state.show_panel = f.show_panel;
  ui_.view().set_camera_pose(f.camera);
  remember_file(state, path, true);
  session_.set_message("loaded the session " + absolute_path(path));
}

void StudioHost::capture(const std::string& path) {
  try {
    write_png(ui_.read_frame(), path);
    session_.set_message("wrote " + absolute_path(path));
  } catch (const std::exception& e) {
    session_.set_error(std::string("screenshot not written: ") + e.what());
  }
}

void StudioHost::screenshot(const std::string& path) {
  shot_ = path;
  // ImGui lays a window out over a frame or two; headless draws them now.
  shot_frames_left_ = immediate_ ? 2 : 1;
  if (immediate_)
    while (shot_) draw_frame(fb_width_, fb_height_);
}

void StudioHost::record_start(const std::string& path) {
  record_ = path;
  if (immediate_) draw_frame(fb_width_, fb_height_);
}

void StudioHost::start_recording(const std::string& path) {
  if (recorder_.active()) finish_recording();
  const mjrRect v = ui_.view_rect();
  try {
    recorder_.start(path, v.width, v.height, session_.settings().run.fps);
    session_.set_message("recording " + absolute_path(path));
  } catch (const std::exception& e) {
    session_.set_error(std::string("cannot record: ") + e.what());
  }
}

void StudioHost::record_stop() { finish_recording(); }

void StudioHost::finish_recording() {
  if (!recorder_.active()) return;
  try {
    session_.set_message(recorder_.finish());
  } catch (const std::exception& e) {
    session_.set_error(std::string("recording failed: ") + e.what());
  }
}

int StudioHost::lockstep_chunk() const {
  if (!immediate_) return 5;  // a window draws a frame per chunk
  if (!recorder_.active() || !session_.sim().started()) return 1 << 20;
  // One video frame of simulated time per chunk.
  const double per_frame = 1.0 / (session_.settings().run.fps * session_.sim().dt());
  return std::max(1, static_cast<int>(std::floor(per_frame + 1e-9)));
}

void StudioHost::lockstep_advanced() {
  if (immediate_ && recorder_.active()) draw_frame(fb_width_, fb_height_);
}

void StudioHost::begin_play() {
  play_stats_ = {};
  last_frame_.reset();
}

nlohmann::json StudioHost::frame_stats() const { return play_stats_.to_json(); }

bool StudioHost::show(const std::string& name, bool on) {
  PanelState& s = ui_.state();
  if (name == "plots") s.show_plots = on;
  else if (name == "ghosts") s.view.ghosts = on;
  else if (name == "trace") s.view.trace = on;
  else if (name == "overlay") s.view.overlay = on;
  else if (name == "plan" || name == "run" || name == "task" || name == "cost" || name == "plant" ||
           name == "disturbance" || name == "files" || name == "view")
    s.open_sections[name] = on;
  else return false;
  return true;
}

void StudioHost::camera(double azimuth, double elevation, double distance) {
  ui_.view().set_camera(azimuth, elevation, distance);
}

}  // namespace has::studio
