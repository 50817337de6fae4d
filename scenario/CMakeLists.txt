# The scenario file: the task description `hybrid-studio plan` reads and the studio
# saves as its settings. nlohmann/json stays an implementation detail of the .cpp.
add_library(has_scenario STATIC
  random_scenario.cpp
  reference.cpp
  run_settings.cpp
  scenario.cpp
  scenario_json.cpp)
target_include_directories(has_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_scenario
  PUBLIC has_model has_sim
  PRIVATE has_files nlohmann_json::nlohmann_json)
target_compile_options(has_scenario PRIVATE ${HAS_WARNINGS})
