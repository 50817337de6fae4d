# Executing plans on the MuJoCo plant: run modes (open loop, feedback, MPC),
# disturbances and model mismatch.
add_library(has_sim STATIC
  closed_loop.cpp
  control_law.cpp
  disturbance.cpp
  run_mode.cpp)
target_include_directories(has_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_sim PUBLIC has_ankle)
target_compile_options(has_sim PRIVATE ${HAS_WARNINGS})
