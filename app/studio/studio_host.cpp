#include "app/studio/studio_host.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "render/image_io.h"

namespace has::studio {

nlohmann::json FrameStats::to_json() const {
  return {{"frames", frames},
          {"seconds", seconds},
          {"fps", seconds > 0.0 ? (frames - 1) / seconds : 0.0},
          {"worst_frame_ms", worst_frame_ms}};
}

StudioHost::StudioHost(StudioSession& session, StudioUi& ui, bool immediate,
                       std::function<void()> new_frame)
    : session_(session), ui_(ui), immediate_(immediate), new_frame_(std::move(new_frame)) {}

StudioHost::~StudioHost() = default;

double StudioHost::fps() const { return fps_; }

void StudioHost::count_frame() {
  const Clock::time_point now = Clock::now();
  if (last_frame_) {
    const double ms = std::chrono::duration<double, std::milli>(now - *last_frame_).count();
    play_stats_.seconds += ms / 1000.0;
    play_stats_.worst_frame_ms = std::max(play_stats_.worst_frame_ms, ms);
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
  if (new_frame_) new_frame_();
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
  if (requests.screenshot) screenshot(*requests.screenshot);
  if (requests.record_start) record_start(*requests.record_start);
  if (requests.record_stop) record_stop();
}

void StudioHost::capture(const std::string& path) {
  try {
    write_png(ui_.read_frame(), path);
    session_.set_message("wrote " + path);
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
    session_.set_message("recording " + path);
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
