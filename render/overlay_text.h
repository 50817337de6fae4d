// Where the overlay's text goes (render/overlay.h). MuJoCo draws every character of its
// own text as a glBitmap, which software OpenGL pays for dearly: about 15 to 30 us a
// character under llvmpipe (measured with mjr_label and mjr_overlay at 1280x800), so the
// overlay's 250 characters cost about 3.5 ms of the studio's frame. A caller with a
// cheaper text renderer (the studio: ImGui's batched draw list) hands it to
// OverlayPainter::draw; headless frames and videos use MuJoCo's.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

namespace has {

// mjr_overlay's padding around and between its blocks' text (render_gl2.c), which the
// overlay's layout and other block drawers follow.
inline constexpr int kOverlayPad = 5;

class OverlayText {
 public:
  virtual ~OverlayText() = default;
  // Pixels of the framebuffer.
  virtual int width(const std::string& s) const = 0;
  virtual int line_height() const = 0;
  // s with the bottom-left corner of its line at (x, y): framebuffer pixels, origin at
  // the bottom left, as mjrRect.
  virtual void text(int x, int y, const std::string& s, const float rgb[3]) = 0;
  // mjr_overlay's block: lines of `labels` and, if `values` is not empty, their values in
  // a second column ('\n' between lines), in white on a dark translucent box in the
  // corner `grid` (mjGRID_TOPLEFT or mjGRID_TOPRIGHT) of `rect`.
  virtual void block(int grid, const mjrRect& rect, const std::string& labels,
                     const std::string& values) = 0;
};

// MuJoCo's own text in con's normal font (mjr_label, mjr_overlay). con must outlive it.
class MujocoOverlayText : public OverlayText {
 public:
  explicit MujocoOverlayText(const mjrContext& con) : con_(con) {}
  int width(const std::string& s) const override;
  int line_height() const override { return con_.charHeight; }
  void text(int x, int y, const std::string& s, const float rgb[3]) override;
  void block(int grid, const mjrRect& rect, const std::string& labels,
             const std::string& values) override;

 private:
  const mjrContext& con_;
};

}  // namespace has
