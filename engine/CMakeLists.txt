# The optimal-control engine: dynamics back-ends, cost, box QP, ILQG and its
# escape from poor local optima, and the planner thread.
add_library(has_engine STATIC
  analytic_dynamics.cpp
  best_optimum.cpp
  box_qp.cpp
  ilqg.cpp
  mujoco_dynamics.cpp
  planner_thread.cpp
  thread_pool.cpp
  problem.cpp
  quadratic_cost.cpp
  trajectory.cpp)
target_include_directories(has_engine PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(has_engine PUBLIC has_model Threads::Threads)
target_compile_options(has_engine PRIVATE ${HAS_WARNINGS})
