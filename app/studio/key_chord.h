// Key chords by name, for the script's `key` and `type`: "backspace", "enter", "ctrl+a",
// "shift+tab", "f1", "a", "7", "[", ... to GLFW key codes, so a scripted key takes the
// same path as the window's (the input queue, then ImGui or the studio's own keys).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace has::studio {

struct KeyChord {
  int key = 0;                 // GLFW key code
  int mods = 0;                // GLFW modifier bits
  std::vector<int> modifiers;  // the modifier keys held, as GLFW key codes
};

// Names are case-insensitive; modifiers "ctrl+", "shift+", "alt+" in front.
std::optional<KeyChord> parse_chord(const std::string& chord);

}  // namespace has::studio
