// What the window and the headless driver share: drawing a frame of the studio and
// carrying out what the panel, the keys or the script ask of the pixels (screenshots,
// recording), plus the frame-rate measurement. It is the script's ScriptHost.
//
// In a window, frames come from the render loop: a screenshot is taken at the next
// frame (the script waits for it). Headless (`immediate`), there is no loop: a
// screenshot draws its frames on the spot, and a recording draws one per video frame
// of simulated time as a lockstep run advances.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/input_queue.h"
#include "app/studio/key_bindings.h"
#include "app/studio/recorder.h"
#include "app/studio/session.h"
#include "app/studio/session_script.h"
#include "app/studio/studio_ui.h"

namespace has::studio {

struct FrameStats {
  long frames = 0;
  double seconds = 0.0;        // wall time from the first frame to the last
  double worst_frame_ms = 0.0;
  std::vector<double> frame_ms;  // every frame time (one double a frame; a play is minutes at most)
  // frames, seconds, fps, worst_frame_ms and the frame-time percentiles p50_ms, p99_ms.
  nlohmann::json to_json() const;
};

class StudioHost final : public ScriptHost {
 public:
  // new_frame: the back-ends' NewFrame calls (and, headless, io.DeltaTime), run before
  // every frame is drawn.
  // window_action: what only the window can do (quit, fullscreen); null headless.
  StudioHost(StudioSession& session, StudioUi& ui, bool immediate, std::function<void()> new_frame,
             std::function<void(KeyAction)> window_action = nullptr);
  ~StudioHost() override;

  // Draws one frame into the current framebuffer and then does what is due: the panel's
  // requests, a pending screenshot, the recording's frames, the statistics.
  void draw_frame(int fb_width, int fb_height);
  // The size frames drawn on the host's own initiative (headless) have.
  void set_framebuffer_size(int width, int height) {
    fb_width_ = width;
    fb_height_ = height;
  }
  const FrameStats& stats() const { return play_stats_; }
  double fps() const;  // over the last second or so, for the panel
  // Finishes a recording still running (at exit); the result goes to the session.
  void finish_recording();
  // The window's key and character callbacks queue here (input_queue.h); each frame
  // feeds ImGui and carries out the studio's own keys (key_bindings.h).
  InputQueue& input() { return input_; }
  void run(KeyAction action);

  // ScriptHost
  void screenshot(const std::string& path) override;
  void record_start(const std::string& path) override;
  void record_stop() override;
  bool busy() const override {
    return shot_.has_value() || record_.has_value() || click_.has_value() || drag_.has_value() ||
           !input_.empty();
  }
  int lockstep_chunk() const override;
  void lockstep_advanced() override;
  void begin_play() override;
  nlohmann::json frame_stats() const override;
  bool show(const std::string& name, bool on) override;
  void camera(double azimuth, double elevation, double distance) override;
  void click(double x, double y) override;
  void throttle(double ms) override { throttle_ms_ = ms; }
  void save_session(const std::string& path) override;
  void load_session(const std::string& path) override;
  // "ctrl+NAME" locates NAME and holds Ctrl for the click.
  std::optional<std::pair<double, double>> locate(const std::string& name) override;
  bool drag(const std::string& name, double seconds) override;
  bool key(const std::string& chord) override;
  void type(const std::string& text) override;
  nlohmann::json layout() override;

 private:
  void capture(const std::string& path);
  void start_recording(const std::string& path);
  void count_frame();
  void feed_input();
  void drain();         // headless: draw frames until the scripted input is taken
  void fresh_layout();  // headless: a frame drawn now, so the layout is current

  struct Click {
    double x, y;
    bool ctrl = false;  // Ctrl held (Ctrl+click a slider to type its value)
    int frame = 0;      // 0 hover, 1 press, 2 release, 3 away
  };

  // A scripted drag: pressed at the control's centre, swept across its width and back
  // every 2 s until `until`, then released.
  struct Drag {
    double x0, x1, y;
    std::chrono::steady_clock::time_point begin, until;
    bool released = false;
  };

  StudioSession& session_;
  StudioUi& ui_;
  bool immediate_;
  std::function<void()> new_frame_;
  std::function<void(KeyAction)> window_action_;
  InputQueue input_;
  std::optional<Click> click_;
  std::optional<Drag> drag_;
  double throttle_ms_ = 0.0;
  bool next_click_ctrl_ = false;  // set by locate("ctrl+NAME") for the click that follows
  int fb_width_ = 0, fb_height_ = 0;
  std::optional<std::string> shot_;
  int shot_frames_left_ = 0;
  std::optional<std::string> record_;  // starts after the next frame: the view's size is known then
  StudioRecorder recorder_;

  using Clock = std::chrono::steady_clock;
  std::optional<Clock::time_point> last_frame_;
  FrameStats play_stats_;  // since the last begin_play (or the start)
  Clock::time_point fps_since_ = Clock::now();
  long fps_frames_ = 0;
  double fps_ = 0.0;
};

}  // namespace has::studio
