#include "app/studio/key_bindings.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "app/studio/session.h"

namespace has::studio {
namespace {

std::string speed_text(const char* verb) {
  char text[96];
  std::snprintf(text, sizeof text, "%s the simulation speed (%gx to %gx, the speed slider's range)", verb,
                kMinSpeed, kMaxSpeed);
  return text;
}

}  // namespace

const std::vector<Binding>& bindings() {
  static const std::string faster = speed_text("double"), slower = speed_text("halve");
  static const std::vector<Binding> list = {
      {KeyAction::kNone, "left drag", "rotate the camera (with Shift: about the vertical)", {}},
      {KeyAction::kNone, "right drag", "pan the camera (with Shift: horizontally)", {}},
      {KeyAction::kNone, "middle drag, scroll", "zoom", {}},
      {KeyAction::kNone, "double-click", "select the body under the cursor; on empty space: deselect", {}},
      {KeyAction::kNone, "Ctrl + right drag", "push the selected link with a force (a spring to the cursor, drawn pink)", {}},
      {KeyAction::kNone, "Ctrl + left drag", "twist the selected link with a torque", {}},
      {KeyAction::kNone, "drop a file", "`.json`: load it as settings; anything else: open it as an MJCF", {}},
      {KeyAction::kPause, "space", "pause / resume (the view says PAUSED)", {GLFW_KEY_SPACE}},
      {KeyAction::kReset, "Backspace", "reset the trial to its start", {GLFW_KEY_BACKSPACE}},
      {KeyAction::kStep, "right arrow", "one control step (while paused)", {GLFW_KEY_RIGHT}},
      {KeyAction::kReplan, "R", "re-plan now", {GLFW_KEY_R}},
      {KeyAction::kFaster, "+", faster.c_str(), {GLFW_KEY_EQUAL, GLFW_KEY_KP_ADD}},
      {KeyAction::kFaster, "+", faster.c_str(), {GLFW_KEY_EQUAL}, kModShift},
      {KeyAction::kSlower, "-", slower.c_str(), {GLFW_KEY_MINUS, GLFW_KEY_KP_SUBTRACT}},
      {KeyAction::kScreenshot, "F12", "screenshot, numbered (studio-0001.png, ...; the name in Files)", {GLFW_KEY_F12}},
      {KeyAction::kHelp, "F1", "show / hide this list of keys and mouse actions", {GLFW_KEY_F1}},
      {KeyAction::kTogglePanel, "Tab", "hide / show the control panel", {GLFW_KEY_TAB}},
      {KeyAction::kTogglePlots, "Shift+Tab", "hide / show the plots", {GLFW_KEY_TAB}, kModShift},
      {KeyAction::kClearSelection, "Esc", "clear the selection (and close this list)", {GLFW_KEY_ESCAPE}},
      {KeyAction::kPreviousCamera, "[", "previous camera (the free camera, then the MJCF's cameras)", {GLFW_KEY_LEFT_BRACKET}},
      {KeyAction::kNextCamera, "]", "next camera", {GLFW_KEY_RIGHT_BRACKET}},
      {KeyAction::kFullscreen, "F5", "fullscreen / window", {GLFW_KEY_F5}},
      {KeyAction::kReloadModel, "Ctrl+L", "reload the MJCF from its file (a broken file leaves the current model)", {GLFW_KEY_L}, kModControl},
      {KeyAction::kQuit, "Ctrl+Q", "quit", {GLFW_KEY_Q}, kModControl},
  };
  return list;
}

const Binding* binding_for(int key, int mods) {
  const int held = mods & (kModShift | kModControl);
  for (const Binding& b : bindings())
    if (b.mods == held && std::find(b.keys.begin(), b.keys.end(), key) != b.keys.end()) return &b;
  return nullptr;
}

std::string bindings_markdown() {
  std::string out = "| input | does |\n|---|---|\n";
  const char* previous = nullptr;
  for (const Binding& b : bindings()) {
    // One row per input the user reads (Shift+= and = are both "+").
    if (previous && std::string(previous) == b.input) continue;
    out += std::string("| ") + b.input + " | " + b.does + " |\n";
    previous = b.input;
  }
  return out;
}

}  // namespace has::studio
