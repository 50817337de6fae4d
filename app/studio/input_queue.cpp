#include "app/studio/input_queue.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <iterator>
#include <utility>

namespace has::studio {
namespace {

bool is_modifier(int key) {
  switch (key) {
    case GLFW_KEY_LEFT_CONTROL: case GLFW_KEY_RIGHT_CONTROL:
    case GLFW_KEY_LEFT_SHIFT: case GLFW_KEY_RIGHT_SHIFT:
    case GLFW_KEY_LEFT_ALT: case GLFW_KEY_RIGHT_ALT:
    case GLFW_KEY_LEFT_SUPER: case GLFW_KEY_RIGHT_SUPER:
      return true;
    default:
      return false;
  }
}

bool valid_key(const ImGuiIO& io, int key) {
  return key >= 0 && key < static_cast<int>(std::size(io.KeysDown));
}

// As ImGui's GLFW back-end derives them: from the modifier keys held.
void update_modifiers(ImGuiIO& io) {
  const auto down = [&](int a, int b) { return io.KeysDown[a] || io.KeysDown[b]; };
  io.KeyCtrl = down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL);
  io.KeyShift = down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT);
  io.KeyAlt = down(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT);
  io.KeySuper = down(GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER);
}

}  // namespace

void map_glfw_keys(ImGuiIO& io) {
  const std::pair<ImGuiKey, int> map[] = {
      {ImGuiKey_Tab, GLFW_KEY_TAB},           {ImGuiKey_LeftArrow, GLFW_KEY_LEFT},
      {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},  {ImGuiKey_UpArrow, GLFW_KEY_UP},
      {ImGuiKey_DownArrow, GLFW_KEY_DOWN},    {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
      {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN}, {ImGuiKey_Home, GLFW_KEY_HOME},
      {ImGuiKey_End, GLFW_KEY_END},           {ImGuiKey_Insert, GLFW_KEY_INSERT},
      {ImGuiKey_Delete, GLFW_KEY_DELETE},     {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
      {ImGuiKey_Space, GLFW_KEY_SPACE},       {ImGuiKey_Enter, GLFW_KEY_ENTER},
      {ImGuiKey_Escape, GLFW_KEY_ESCAPE},     {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER},
      {ImGuiKey_A, GLFW_KEY_A},               {ImGuiKey_C, GLFW_KEY_C},
      {ImGuiKey_V, GLFW_KEY_V},               {ImGuiKey_X, GLFW_KEY_X},
      {ImGuiKey_Y, GLFW_KEY_Y},               {ImGuiKey_Z, GLFW_KEY_Z}};
  for (const auto& [imgui_key, glfw_key] : map) io.KeyMap[imgui_key] = glfw_key;
}

void InputQueue::push_key(int key, bool down, int mods) {
  KeyEvent e;
  e.key = key;
  e.down = down;
  e.mods = mods;
  events_.push_back(e);
}

void InputQueue::push_char(unsigned codepoint) {
  KeyEvent e;
  e.is_char = true;
  e.codepoint = codepoint;
  events_.push_back(e);
}

std::vector<KeyEvent> InputQueue::feed(ImGuiIO& io) {
  std::vector<KeyEvent> presses;
  std::vector<int> changed_now;  // keys that went down or up in this frame
  bool key_pressed = false;      // a non-modifier key went down in this frame
  bool char_fed = false;
  while (!events_.empty()) {
    const KeyEvent e = events_.front();
    if (e.is_char) {
      // One character per frame after a key press, so that the key's own character and
      // the next key's stay in their order with respect to Backspace and the arrows.
      if (char_fed && key_pressed) break;
      io.AddInputCharacter(e.codepoint);
      char_fed = true;
      events_.pop_front();
      continue;
    }
    if (!valid_key(io, e.key)) {
      events_.pop_front();
      continue;
    }
    // A key changes at most once a frame (so a frame sees every press and release),
    // and one key other than a modifier goes down a frame.
    if (std::find(changed_now.begin(), changed_now.end(), e.key) != changed_now.end()) break;
    if (e.down && !is_modifier(e.key) && (key_pressed || char_fed)) break;
    // A modifier held for a key stays held in the frame that sees the key pressed (xdotool
    // releases Ctrl before A, and the frame would see a plain A).
    if (!e.down && is_modifier(e.key) && key_pressed) break;
    io.KeysDown[e.key] = e.down;
    update_modifiers(io);

    changed_now.push_back(e.key);
    if (e.down && !is_modifier(e.key)) {
      key_pressed = true;
      presses.push_back(e);
    }
    events_.pop_front();
  }
  return presses;
}

}  // namespace has::studio
