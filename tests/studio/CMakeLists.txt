# test_studio: the interactive studio. In-process: the live simulation (lockstep runs
# equal run_closed_loop step for step; real-time MPC never floods the planner), the
# session (masks and weights change the plan, settings round-trip, bad files leave it as
# it was) and the session script. Out of process: the hybrid-studio executable runs
# scripted sessions in a window under xvfb-run and headless through OSMesa, and its
# screenshots are checked for the panel and the scene.
# In-process as well: the parts of the window without a window (the input queue fed to
# a real ImGui context, the key list against the user guide, the layout, the plots'
# ranges, the panel's sentences). Out of process, the layout and input tests drive the
# headless studio with scripted clicks and keys.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_IMGUI REQUIRED IMPORTED_TARGET imgui)
has_add_test(test_studio
  test_live_simulation.cpp
  test_session.cpp
  test_session_script.cpp
  test_studio_executable.cpp
  test_studio_input.cpp
  test_studio_parts.cpp
  test_studio_ui.cpp)
target_link_libraries(test_studio PRIVATE has_studio has_studio_core has_render PkgConfig::TEST_IMGUI
                      nlohmann_json::nlohmann_json)
target_compile_definitions(test_studio PRIVATE HAS_STUDIO_EXE="$<TARGET_FILE:hybrid-studio>"
                           HAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_studio hybrid-studio)
