// The input queue (app/studio/input_queue.h) fed to a real Dear ImGui 1.86 context with
// an InputText, no window: keys typed faster than the frames come (every event of a
// burst arrives before the next frame, as at a few frames per second) all reach the
// field, in order, and Ctrl+A selects all. The same burst handed to ImGui at once, as
// its GLFW back-end does, loses keys: the test of the defect the queue fixes.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <functional>
#include <string>
#include <vector>

#include "app/studio/input_queue.h"
#include "app/studio/key_chord.h"

namespace has::studio {
namespace {

// An ImGui context that can run frames without a renderer: fonts built, the key map of
// ImGui's GLFW back-end (1.86), a focused text field holding `text`.
class ImGuiField {
 public:
  explicit ImGuiField(std::string text) : text_(std::move(text)) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(640, 480);
    io.DeltaTime = 1.0f / 3.0f;  // 3 fps: the frame rate at which the keys were lost
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    map_glfw_keys(io);
    // The field takes the keyboard focus over three frames (and selects its text).
    for (int i = 0; i < 3; ++i) frame();
    frame([](ImGuiIO& io) { io.KeysDown[GLFW_KEY_END] = true; });  // the cursor at the end
    frame([](ImGuiIO& io) { io.KeysDown[GLFW_KEY_END] = false; });
  }
  ~ImGuiField() { ImGui::DestroyContext(); }

  // One frame; `before` runs first (what a driver does before NewFrame).
  void frame(const std::function<void(ImGuiIO&)>& before = nullptr) {
    if (before) before(ImGui::GetIO());
    ImGui::NewFrame();
    ImGui::Begin("field");
    if (frames_++ == 0) ImGui::SetKeyboardFocusHere();
    ImGui::InputText("##text", &text_);
    ImGui::End();
    ImGui::EndFrame();
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  int frames_ = 0;
};

// Key events as a keyboard sends them.
struct Burst {
  std::vector<KeyEvent> events;
  Burst& key(const std::string& chord) {
    const KeyChord k = *parse_chord(chord);
    for (int m : k.modifiers) add(m, true, 0);
    add(k.key, true, k.mods);
    add(k.key, false, k.mods);
    for (auto m = k.modifiers.rbegin(); m != k.modifiers.rend(); ++m) add(*m, false, 0);
    return *this;
  }
  Burst& type(const std::string& text) {
    for (char c : text) {
      const int key = parse_chord(std::string(1, c))->key;
      add(key, true, 0);
      KeyEvent ch;
      ch.is_char = true;
      ch.codepoint = static_cast<unsigned char>(c);
      events.push_back(ch);
      add(key, false, 0);
    }
    return *this;
  }
  void add(int key, bool down, int mods) {
    KeyEvent e;
    e.key = key;
    e.down = down;
    e.mods = mods;
    events.push_back(e);
  }
};

// The burst through the queue: every event before the first frame, then frames until
// the queue is empty (and one more for the last release).
std::string through_queue(const std::string& start, const Burst& burst, int* frames = nullptr) {
  ImGuiField field(start);
  InputQueue queue;
  for (const KeyEvent& e : burst.events) {
    if (e.is_char) queue.push_char(e.codepoint);
    else queue.push_key(e.key, e.down, e.mods);
  }
  int n = 0;
  while (!queue.empty() && n < 1000) {
    field.frame([&](ImGuiIO& io) { queue.feed(io); });
    ++n;
  }
  field.frame();
  if (frames) *frames = n;
  return field.text();
}

// The burst as ImGui 1.86's GLFW back-end hands it over: every event applied to io at
// once, then one frame.
std::string all_at_once(const std::string& start, const Burst& burst) {
  ImGuiField field(start);
  field.frame([&](ImGuiIO& io) {
    for (const KeyEvent& e : burst.events) {
      if (e.is_char) {
        io.AddInputCharacter(e.codepoint);
        continue;
      }
      io.KeysDown[e.key] = e.down;
      io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL];
    }
  });
  field.frame();
  return field.text();
}

TEST(InputQueue, FiveQuickBackspacesRemoveFiveCharacters) {
  Burst burst;
  for (int i = 0; i < 5; ++i) burst.key("backspace");
  int frames = 0;
  EXPECT_EQ(through_queue("1234567", burst, &frames), "12");
  EXPECT_GE(frames, 5) << "one press a frame";
  // Without the queue the frame sees no Backspace down at all.
  EXPECT_NE(all_at_once("1234567", burst), "12");
}

TEST(InputQueue, CtrlASelectsAllSoTypingReplacesTheField) {
  Burst burst;
  burst.key("ctrl+a").type("8000").key("backspace").key("backspace");
  EXPECT_EQ(through_queue("100", burst), "80");
  EXPECT_NE(all_at_once("100", burst), "80");
}

TEST(InputQueue, CtrlReleasedBeforeTheKeyStillModifiesIt) {
  // As xdotool sends ctrl+a: Ctrl down, A down, Ctrl up, A up.
  Burst burst;
  burst.add(GLFW_KEY_LEFT_CONTROL, true, 0);
  burst.add(GLFW_KEY_A, true, GLFW_MOD_CONTROL);
  burst.add(GLFW_KEY_LEFT_CONTROL, false, GLFW_MOD_CONTROL);
  burst.add(GLFW_KEY_A, false, 0);
  burst.type("7");
  EXPECT_EQ(through_queue("100", burst), "7");
}

TEST(InputQueue, CharactersKeepTheirPlaceAmongTheKeys) {
  // "ab", Backspace, "c": the Backspace deletes the b, not the c.
  Burst burst;
  burst.type("ab").key("backspace").type("c");
  EXPECT_EQ(through_queue("", burst), "ac");
}

TEST(InputQueue, AFrameSeesEveryPressAndTheStudiosKeysComeOutInOrder) {
  InputQueue queue;
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  queue.push_key(GLFW_KEY_R, true, 0);
  queue.push_key(GLFW_KEY_R, false, 0);
  queue.push_key(GLFW_KEY_SPACE, true, 0);
  queue.push_key(GLFW_KEY_SPACE, false, 0);
  std::vector<int> pressed;
  std::vector<bool> r_down;
  for (int frame = 0; frame < 4; ++frame) {
    for (const KeyEvent& e : queue.feed(io)) pressed.push_back(e.key);
    r_down.push_back(io.KeysDown[GLFW_KEY_R]);
  }
  EXPECT_EQ(pressed, (std::vector<int>{GLFW_KEY_R, GLFW_KEY_SPACE}));
  EXPECT_EQ(r_down, (std::vector<bool>{true, false, false, false})) << "R held for exactly one frame";
  EXPECT_TRUE(queue.empty());
  ImGui::DestroyContext();
}

}  // namespace
}  // namespace has::studio
