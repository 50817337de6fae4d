# The interactive studio (`hybrid-studio studio`), in two libraries:
#   has_studio_core  the session without a window: settings, planner threads, the live
#                    simulation, the session script, the status dump (no GL; unit-tested
#                    in-process by tests/studio);
#   has_studio       the window (GLFW), the headless driver (OSMesa), the MuJoCo view,
#                    the Dear ImGui panel, status bar and plots, the keys (one list) and
#                    their input queue, screenshots and recording.
add_library(has_studio_core STATIC
  comparison.cpp
  live_simulation.cpp
  numbered_path.cpp
  parameter_help.cpp
  plan_request.cpp
  session.cpp
  session_script.cpp
  session_status.cpp
  spectra_cache.cpp
  studio_layout.cpp
  trace_path.cpp
  ui_text.cpp)
target_include_directories(has_studio_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_studio_core PUBLIC has_app has_engine has_sim has_scenario nlohmann_json::nlohmann_json)
target_compile_features(has_studio_core PUBLIC cxx_std_20)
target_compile_options(has_studio_core PRIVATE ${HAS_WARNINGS})

find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
add_library(has_studio STATIC
  gl_provider.cpp
  imgui_overlay_text.cpp
  input_queue.cpp
  key_bindings.cpp
  key_chord.cpp
  panel.cpp
  plot_widget.cpp
  recorder.cpp
  session_file.cpp
  status_bar.cpp
  studio_headless.cpp
  studio_host.cpp
  studio_main.cpp
  studio_plots.cpp
  studio_ui.cpp
  studio_view.cpp
  studio_window.cpp)
target_include_directories(has_studio PUBLIC ${PROJECT_SOURCE_DIR})
# ImGui and GLFW come in through imported targets, so their headers are SYSTEM headers.
# No libGL is linked here: gl_provider.cpp defines the GL entry points the studio uses
# and forwards them to the provider chosen at startup (see gl_provider.h).
target_link_libraries(has_studio
  PUBLIC has_studio_core has_render
  PRIVATE PkgConfig::IMGUI PkgConfig::GLFW ${CMAKE_DL_LIBS})
target_compile_options(has_studio PRIVATE ${HAS_WARNINGS})
