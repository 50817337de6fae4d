# The command line on top of the libraries. has_app holds what the commands (and the
# studio, later) share; hybrid-studio is the executable.
add_library(has_app STATIC
  certify_command.cpp
  certify_problem.cpp
  output_files.cpp
  plan_files.cpp
  plan_spectra.cpp
  planning.cpp
  record.cpp
  reproduce.cpp
  reproduce_figures.cpp
  tracking_figure.cpp
  trajectory_csv.cpp)
target_include_directories(has_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_app PUBLIC has_analysis has_engine has_certify has_sim has_scenario has_plot has_render nlohmann_json::nlohmann_json PRIVATE has_files)
target_compile_options(has_app PRIVATE ${HAS_WARNINGS})

# The interactive studio (app/studio/): `hybrid-studio studio`.
add_subdirectory(studio)

add_executable(hybrid-studio main.cpp)
target_link_libraries(hybrid-studio PRIVATE has_app has_studio CLI11::CLI11)
target_compile_options(hybrid-studio PRIVATE ${HAS_WARNINGS})
