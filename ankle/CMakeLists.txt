# The ankle as the engine's plant: its dynamics back-ends (analytic reference, MuJoCo),
# its problem (actuator sets, the control box), the search for the best plan (slack-law
# continuation, the ankle's starts) and the planner thread's request; the engine's
# templates instantiated at the ankle's dimensions.
add_library(has_ankle STATIC
  analytic_dynamics.cpp
  best_optimum.cpp
  ilqg.cpp
  mujoco_dynamics.cpp
  planner_thread.cpp
  problem.cpp
  scheduled_dynamics.cpp
  schedule_polish.cpp
  polish_memo.cpp
  polish_paths.cpp
  trajectory.cpp)
target_include_directories(has_ankle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_ankle PUBLIC has_engine has_model)
target_compile_options(has_ankle PRIVATE ${HAS_WARNINGS})
