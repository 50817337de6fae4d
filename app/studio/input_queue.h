// Keyboard events kept until Dear ImGui can take them. ImGui 1.86 has no input queue:
// its GLFW back-end sets io.KeysDown[key] in the key callback, so a key pressed and
// released between two frames is never seen down by a NewFrame, and is lost (at a few
// frames per second, quick Backspaces and Ctrl+A). Here the window's callbacks only
// queue the events; before each frame feed() hands ImGui at most one key press, and a
// key's release only in a frame after the one that saw it pressed. Characters keep
// their place among the keys, so "a", Backspace, "b" edits in that order.
#pragma once

#include <deque>
#include <vector>

#include <imgui.h>

namespace has::studio {

struct KeyEvent {
  bool is_char = false;
  int key = 0;            // GLFW key code (is_char false)
  bool down = false;
  int mods = 0;           // GLFW modifier bits at the event
  unsigned codepoint = 0; // is_char true
};

// io.KeyMap as ImGui 1.86's GLFW back-end sets it (GLFW key codes index io.KeysDown):
// the headless studio has no platform back-end and sets it with this.
void map_glfw_keys(ImGuiIO& io);

class InputQueue {
 public:
  void push_key(int key, bool down, int mods);  // GLFW_REPEAT is not queued: ImGui repeats
  void push_char(unsigned codepoint);

  // Feeds io (KeysDown, KeyCtrl/Shift/Alt/Super, input characters) with the events one
  // frame can take; returns the key presses fed, in order, for the studio's own keys.
  std::vector<KeyEvent> feed(ImGuiIO& io);
  bool empty() const { return events_.empty(); }

 private:
  std::deque<KeyEvent> events_;
};

}  // namespace has::studio
