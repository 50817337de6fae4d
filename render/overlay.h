// 2D overlays that make a frame self-explanatory, drawn with MuJoCo's 2D functions
// (mjr_overlay, mjr_rectangle, mjr_label, mjr_figure) over a rendered scene:
//   top           a caption band: the title line on the left, the time on the right;
//   top left      below it, the cost, the target and the current angle;
//   top right     a key to the scene (pressure colour, slack strings, motor arc, ghosts);
//   bottom left   the torque split as two signed bars on one common scale (muscles
//                 tau_a, motor tau_m), with their values;
//   bottom right  a live figure of tau_a and tau_m over the last few seconds.
// Colours match the scene: orange for the muscles, green for the motor. Frames narrower
// than 480 pixels get only the caption band and the bars (the rest would cover the
// ankle).
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/overlay_text.h"

namespace has {

struct OverlayInfo {
  double time = 0.0;                                        // s
  std::string title;                                        // e.g. "Case 2 - hybrid - MPC"
  double cost = std::numeric_limits<double>::quiet_NaN();   // NaN: not shown
  double target_theta = 0.0;                                // rad
  double tau_a = 0.0, tau_m = 0.0;                          // N m, signed
  // Same length, times ascending; the figure shows the part within the window
  // ending at `time`.
  std::vector<double> history_t, history_tau_a, history_tau_m;
};

struct OverlayStyle {
  double torque_full_scale = 16.0;  // N m at either end of both bars (pneumatic max ~15)
  double history_window = 3.0;      // s shown in the figure
  bool key = true;                  // the key to the scene's colours (top right, if it fits)
};

// What the overlay needs to know of the scene it is drawn over.
struct OverlayScene {
  double theta = std::numeric_limits<double>::quiet_NaN();  // shown as "angle"; NaN: left out
  bool ghosts = false;                                       // the key then explains them
};

class OverlayPainter {
 public:
  explicit OverlayPainter(OverlayStyle style = {});
  ~OverlayPainter();
  OverlayPainter(const OverlayPainter&) = delete;
  OverlayPainter& operator=(const OverlayPainter&) = delete;

  // Draws into the current framebuffer of `con` (its GL context must be current),
  // inside `viewport` (pixels, origin bottom left). The text goes to `text`, or with
  // MuJoCo's own functions if it is null (overlay_text.h); the boxes, bars and the
  // figure are MuJoCo's.
  void draw(const OverlayInfo& info, const OverlayScene& scene, const mjrRect& viewport,
            const mjrContext& con, OverlayText* text = nullptr);

  const OverlayStyle& style() const { return style_; }

 private:
  void draw_text_block(const OverlayInfo& info, double theta, const mjrRect& viewport,
                       OverlayText& text, bool compact);
  void draw_key(const OverlayScene& scene, const mjrRect& viewport, OverlayText& text);
  void draw_torque_bars(const OverlayInfo& info, const mjrRect& viewport, OverlayText& text,
                        bool compact);
  void draw_history(const OverlayInfo& info, const mjrRect& viewport, const mjrContext& con,
                    OverlayText& text);

  OverlayStyle style_;
  std::unique_ptr<mjvFigure> figure_;  // about 800 kB of line buffers: on the heap
};

}  // namespace has
