# The command line on top of the libraries, in two executables so that planning
# processes stay lean (docs/architecture.md, "Two executables"):
#   has_app_planning  what plan, certify and sweep need: scenario -> problem, the plan
#                     and certificate files (no GL, no plotting library);
#   has_app           the rest of the commands' code: record, screenshot, reproduce and
#                     its figures (render/ through OSMesa, plot/ through MathGL).
# hybrid-studio (main.cpp) links only has_app_planning and has_sweep (sweep/), and hands
# the drawing commands to hybrid-studio-gui (gui_main.cpp) beside it, argv unchanged.
add_library(has_app_planning STATIC
  certify_command.cpp
  certify_problem.cpp
  gui_handoff.cpp
  output_files.cpp
  plan_files.cpp
  plan_spectra.cpp
  planning.cpp
  trajectory_csv.cpp)
target_include_directories(has_app_planning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_app_planning PUBLIC has_analysis has_engine has_certify has_sim has_scenario nlohmann_json::nlohmann_json PRIVATE has_files)
target_compile_options(has_app_planning PRIVATE ${HAS_WARNINGS})

add_library(has_app STATIC
  figure_command.cpp
  plan_folder.cpp
  record.cpp
  reproduce.cpp
  reproduce_figures.cpp
  studies.cpp
  sweep_figures.cpp
  tracking_figure.cpp
  tracking_study.cpp
  tracking_study_figure.cpp)
target_include_directories(has_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_app PUBLIC has_app_planning has_sweep has_analysis has_engine has_certify has_sim has_scenario has_plot has_render nlohmann_json::nlohmann_json PRIVATE has_files)
target_compile_options(has_app PRIVATE ${HAS_WARNINGS})
target_compile_definitions(has_app PRIVATE HAS_ASSET_DIR="${HAS_ASSET_DIR}")

# The interactive studio (app/studio/): `hybrid-studio studio`.
add_subdirectory(studio)

add_executable(hybrid-studio-gui gui_main.cpp)
target_link_libraries(hybrid-studio-gui PRIVATE has_app has_studio CLI11::CLI11)
target_compile_options(hybrid-studio-gui PRIVATE ${HAS_WARNINGS})

add_executable(hybrid-studio main.cpp)
target_link_libraries(hybrid-studio PRIVATE has_app_planning has_sweep CLI11::CLI11)
target_compile_options(hybrid-studio PRIVATE ${HAS_WARNINGS})
# Building the command builds the whole of it: the drawing commands live beside it.
add_dependencies(hybrid-studio hybrid-studio-gui)
