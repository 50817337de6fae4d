// Where the studio's four regions go in a window of a given logical size: the control
// panel on the left, the status bar along the bottom of the whole window, the plots
// above it to the right of the panel, the 3D view in the rest. The status bar has a
// fixed height (kStatusLines lines of text), so a message, an error or the recording
// state never moves a control: they live in the bar, not in the panel.
//
// Pure arithmetic (no ImGui), so the layout's rules are tested without a window.
#pragma once

namespace has::studio {

struct LayoutRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // logical pixels, origin top left
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
};

struct StudioLayout {
  LayoutRect panel, plots, view, status;
};

// Lines of the status bar: the planner, the run (and the recording), then two lines for
// the message or error (wrapped; a longer one scrolls inside the bar).
inline constexpr int kStatusLines = 4;
// The smallest window the layout is designed for (docs/user-guide.md).
inline constexpr float kMinLayoutWidth = 1024.0f, kMinLayoutHeight = 640.0f;

// line_height: ImGui's text line height with spacing (font size + item spacing);
// padding: the window padding of the bar on each side.
StudioLayout compute_layout(float width, float height, bool show_plots, float line_height,
                            float padding);

}  // namespace has::studio
