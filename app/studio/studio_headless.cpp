#include "app/studio/studio_headless.h"

#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cstdio>
#include <thread>

#include "app/studio/gl_provider.h"
#include "app/studio/input_queue.h"
#include "app/studio/studio_host.h"
#include "app/studio/studio_ui.h"
#include "render/offscreen_context.h"

namespace has::studio {

int run_headless(StudioSession& session, const HeadlessOptions& options, ScriptRunner& script) {
  using Clock = std::chrono::steady_clock;
  try {
    OffscreenContext context(options.width, options.height);
    use_gl_provider(GlProvider::kOsMesa);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(static_cast<float>(options.width), static_cast<float>(options.height));
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);  // no mouse: nothing hovered
    map_glfw_keys(io);                         // scripted keys are GLFW's, as in the window
    ImGui::StyleColorsDark();
    ImGui_ImplOpenGL2_Init();
    int code = 0;
    {
      StudioUi ui(true, options.width, options.height);
      Clock::time_point last = Clock::now();
      StudioHost host(session, ui, true, [&] {
        const Clock::time_point now = Clock::now();
        io.DeltaTime = std::max(1e-4f, std::chrono::duration<float>(now - last).count());
        last = now;
        ImGui_ImplOpenGL2_NewFrame();
      });
      host.set_framebuffer_size(options.width, options.height);
      Clock::time_point wall = Clock::now();
      try {
        while (script.tick(session, host) != ScriptRunner::State::kDone) {
          if (script.realtime()) {
            const Clock::time_point now = Clock::now();
            session.frame(std::chrono::duration<double>(now - wall).count());
            wall = now;
            host.draw_frame(options.width, options.height);
            continue;
          }
          wall = Clock::now();
          // Nothing to draw: block on the planner rather than spin.
          session.wait_for_planners(std::chrono::milliseconds(20));
        }
      } catch (const ScriptError& e) {
        std::fprintf(stderr, "hybrid-studio: error: %s\n", e.what());
        code = 1;
      }
      host.finish_recording();
    }
    ImGui_ImplOpenGL2_Shutdown();
    ImGui::DestroyContext();
    return code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hybrid-studio: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace has::studio
