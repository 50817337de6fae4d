# test_studio: the interactive studio. In-process: the live simulation (lockstep runs
# equal run_closed_loop step for step; real-time MPC never floods the planner), the
# session (masks and weights change the plan, settings round-trip, bad files leave it as
# it was) and the session script. Out of process: the hybrid-studio executable runs
# scripted sessions in a window under xvfb-run and headless through OSMesa, and its
# screenshots are checked for the panel and the scene.
has_add_test(test_studio
  test_live_simulation.cpp
  test_session.cpp
  test_session_script.cpp
  test_studio_executable.cpp)
target_link_libraries(test_studio PRIVATE has_studio_core has_render nlohmann_json::nlohmann_json)
target_compile_definitions(test_studio PRIVATE HAS_STUDIO_EXE="$<TARGET_FILE:hybrid-studio>")
add_dependencies(test_studio hybrid-studio)
