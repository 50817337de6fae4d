# The optimal-control engine, independent of any plant: ILQG and FDDP with a box QP,
# the plant and cost interfaces, a diagonal quadratic (tracking) cost, trajectories and
# policies, the planner thread, the thread pool and its offered tasks. Templates on the
# state and control dimensions; a plant's adapter (ankle/) instantiates them. It links
# no plant.
add_library(has_engine STATIC
  ilqg.cpp
  offered_task.cpp
  thread_pool.cpp)
target_include_directories(has_engine PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(has_engine PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_options(has_engine PRIVATE ${HAS_WARNINGS})
