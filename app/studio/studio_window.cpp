#include "app/studio/studio_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/studio/gl_provider.h"
#include "app/studio/studio_host.h"
#include "app/studio/studio_ui.h"

namespace has::studio {
namespace {

constexpr double kDoubleClickSeconds = 0.3;

std::string glfw_error;  // the last GLFW error, for the message when the window fails

void on_glfw_error(int code, const char* text) {
  glfw_error = std::string(text ? text : "unknown") + " (GLFW error " + std::to_string(code) + ")";
}

// Everything the GLFW callbacks need, reached through the window's user pointer.
struct Input {
  StudioSession* session = nullptr;
  StudioUi* ui = nullptr;
  StudioHost* host = nullptr;
  double x = 0.0, y = 0.0;        // cursor, logical pixels from the top left
  bool buttons[3] = {false, false, false};
  bool captured = false;          // the press began over ImGui: the drag is ImGui's
  bool pushing = false, rotate = false;
  double last_click = -1.0;
};

Input& input_of(GLFWwindow* w) { return *static_cast<Input*>(glfwGetWindowUserPointer(w)); }

// The cursor in the 3D view, (0, 0) bottom left to (1, 1) top right; false outside.
bool in_view(const Input& in, double* relx, double* rely, double* aspect) {
  const ImVec2 lo = in.ui->view_min(), hi = in.ui->view_max();
  const double w = hi.x - lo.x, h = hi.y - lo.y;
  if (w <= 0 || h <= 0 || in.x < lo.x || in.x > hi.x || in.y < lo.y || in.y > hi.y) return false;
  *relx = (in.x - lo.x) / w;
  *rely = 1.0 - (in.y - lo.y) / h;
  *aspect = w / h;
  return true;
}

void on_cursor(GLFWwindow* w, double x, double y) {
  Input& in = input_of(w);
  const double dx = x - in.x, dy = y - in.y;
  in.x = x;
  in.y = y;
  if (in.captured || !(in.buttons[0] || in.buttons[1] || in.buttons[2])) return;
  const double h = std::max(1.0f, in.ui->view_max().y - in.ui->view_min().y);
  if (in.pushing) {
    in.ui->view().move_perturb(*in.session, in.rotate, dx / h, dy / h);
    return;
  }
  const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  const int button = in.buttons[0] ? 0 : in.buttons[1] ? 1 : 2;
  in.ui->view().drag_camera(button, shift, dx / h, dy / h);
}

void on_button(GLFWwindow* w, int button, int action, int mods) {
  Input& in = input_of(w);
  if (button < 0 || button > 2) return;
  if (action == GLFW_RELEASE) {
    in.buttons[button] = false;
    if (in.pushing) {
      in.ui->view().end_perturb(*in.session);
      in.pushing = false;
    }
    if (!in.buttons[0] && !in.buttons[1] && !in.buttons[2]) in.captured = false;
    return;
  }
  in.buttons[button] = true;
  double relx = 0, rely = 0, aspect = 1;
  if (ImGui::GetIO().WantCaptureMouse || !in_view(in, &relx, &rely, &aspect)) {
    in.captured = true;
    return;
  }
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    const double now = glfwGetTime();
    if (in.last_click >= 0 && now - in.last_click < kDoubleClickSeconds)
      in.ui->view().select(*in.session, relx, rely, aspect);
    in.last_click = now;
  }
  if ((mods & GLFW_MOD_CONTROL) && button != GLFW_MOUSE_BUTTON_MIDDLE) {
    in.rotate = button == GLFW_MOUSE_BUTTON_LEFT;
    in.ui->view().begin_perturb(*in.session, in.rotate, relx, rely, aspect);
    in.pushing = in.ui->view().perturbing();
  }
}

void on_scroll(GLFWwindow* w, double, double dy) {
  Input& in = input_of(w);
  double relx, rely, aspect;
  if (ImGui::GetIO().WantCaptureMouse || !in_view(in, &relx, &rely, &aspect)) return;
  in.ui->view().scroll(dy);
}

// Keys and characters are queued, not given to ImGui at once (input_queue.h).
void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  if (action == GLFW_REPEAT || input_of(w).host == nullptr) return;  // ImGui repeats held keys
  input_of(w).host->input().push_key(key, action == GLFW_PRESS, mods);
}

void on_char(GLFWwindow* w, unsigned int codepoint) {
  if (input_of(w).host != nullptr) input_of(w).host->input().push_char(codepoint);
}

// F5: the primary monitor's whole screen, and back to the window as it was.
void toggle_fullscreen(GLFWwindow* window) {
  static int x = 0, y = 0, width = 0, height = 0;
  if (glfwGetWindowMonitor(window) != nullptr) {
    glfwSetWindowMonitor(window, nullptr, x, y, width, height, GLFW_DONT_CARE);
    return;
  }
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
  if (mode == nullptr) return;
  glfwGetWindowPos(window, &x, &y);
  glfwGetWindowSize(window, &width, &height);
  glfwSetWindowMonitor(window, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
}

// Dear ImGui's default font at the monitor's content scale (HiDPI), and the style's
// sizes with it.
void scale_fonts(GLFWwindow* window) {
  float sx = 1.0f, sy = 1.0f;
  glfwGetWindowContentScale(window, &sx, &sy);
  const float scale = std::clamp(std::max(sx, sy), 1.0f, 4.0f);
  ImFontConfig font;
  font.SizePixels = std::round(13.0f * scale);
  ImGui::GetIO().Fonts->AddFontDefault(&font);
  ImGui::GetStyle().ScaleAllSizes(scale);
}

void on_drop(GLFWwindow* w, int count, const char** paths) {
  if (count < 1 || paths == nullptr || paths[0] == nullptr) return;
  Input& in = input_of(w);
  const std::string path = paths[0];
  PanelState& state = in.ui->state();
  if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0) {
    state.settings_path = path;
    in.session->load_settings(path);
  } else {
    state.model_path = path;
    in.session->open_model(path);
  }
}

}  // namespace

std::string no_display_reason() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((x11 && *x11) || (wayland && *wayland)) return {};
  return "no display: neither DISPLAY nor WAYLAND_DISPLAY is set, so the studio cannot open its window";
}

int run_window(StudioSession& session, const WindowOptions& options, ScriptRunner* script) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    std::fprintf(stderr, "hybrid-studio: error: cannot open the studio's window: %s\n", glfw_error.c_str());
    return 1;
  }
  glfwWindowHint(GLFW_SAMPLES, options.samples);
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, "Hybrid Actuator Studio", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "hybrid-studio: error: cannot open the studio's window: %s\n", glfw_error.c_str());
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(options.vsync ? 1 : 0);
  int code = 0;
  try {
    use_gl_provider(GlProvider::kGlfw);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; leave no imgui.ini behind
    ImGui::StyleColorsDark();
    Input input;
    glfwSetWindowUserPointer(window, &input);
    // Ours first: ImGui's GLFW back-end installs its own and chains to these.
    glfwSetCursorPosCallback(window, on_cursor);
    glfwSetMouseButtonCallback(window, on_button);
    glfwSetScrollCallback(window, on_scroll);
    glfwSetDropCallback(window, on_drop);
    scale_fonts(window);
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    // After ImGui's: its key and character callbacks are replaced (not chained), so
    // every key goes through the queue.
    glfwSetKeyCallback(window, on_key);
    glfwSetCharCallback(window, on_char);
    ImGui_ImplOpenGL2_Init();
    {
      int fb_w = 0, fb_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);
      StudioUi ui(false, fb_w, fb_h);
      StudioHost host(
          session, ui, false,
          [] {
            ImGui_ImplOpenGL2_NewFrame();
            ImGui_ImplGlfw_NewFrame();
          },
          [window](KeyAction action) {
            if (action == KeyAction::kQuit) glfwSetWindowShouldClose(window, GLFW_TRUE);
            if (action == KeyAction::kFullscreen) toggle_fullscreen(window);
          });
      input.session = &session;
      input.ui = &ui;
      input.host = &host;
      bool script_done = script == nullptr;
      double last = glfwGetTime();
      while (!glfwWindowShouldClose(window)) {
        glfwPollEvents();
        const double now = glfwGetTime();
        const double wall = now - last;
        last = now;
        if (!script_done && script->tick(session, host) == ScriptRunner::State::kDone) {
          script_done = true;
          if (script->quit_requested()) break;
        }
        // A script's lockstep runs own the simulated time; real time otherwise.
        if (script_done || script->realtime()) session.frame(wall);
        else session.poll();
        glfwGetFramebufferSize(window, &fb_w, &fb_h);
        if (fb_w > 0 && fb_h > 0) host.draw_frame(fb_w, fb_h);
        glfwSwapBuffers(window);
      }
      host.finish_recording();
      session.sim().set_perturbation(std::nullopt);
    }
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hybrid-studio: error: %s\n", e.what());
    code = 1;
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace has::studio
