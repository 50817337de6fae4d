// Every key and mouse action of the studio, in one list: the window dispatches its keys
// from it, the F1 overlay shows it, and `hybrid-studio studio --print-keys` prints it as
// the Markdown table of docs/user-guide.md (a test checks that the guide's table is
// this list, so the three cannot drift apart).
#pragma once

#include <string>
#include <vector>

namespace has::studio {

enum class KeyAction {
  kNone,  // a mouse action or a drop: described here, handled by the window's callbacks
  kPause, kReset, kStep, kReplan, kFaster, kSlower, kScreenshot,
  kHelp, kTogglePanel, kTogglePlots, kClearSelection, kQuit,
  kPreviousCamera, kNextCamera, kFullscreen, kReloadModel,
};

// Modifier bits of a binding, GLFW's values (GLFW_MOD_SHIFT, GLFW_MOD_CONTROL).
inline constexpr int kModShift = 0x1, kModControl = 0x2;

struct Binding {
  KeyAction action;
  const char* input;  // as the user reads it: "Ctrl+Q", "left drag"
  const char* does;
  // The GLFW key codes that trigger it (none for mouse actions), with exactly `mods`
  // among Shift and Ctrl held.
  std::vector<int> keys;
  int mods = 0;
};

const std::vector<Binding>& bindings();

// The binding a key press triggers (nullptr: none). mods are GLFW's; Alt and Super
// are ignored, Shift and Ctrl must match.
const Binding* binding_for(int key, int mods);

// | input | does | rows of bindings(), with the header.
std::string bindings_markdown();

}  // namespace has::studio
