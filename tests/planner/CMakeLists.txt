# The planner thread, the polishes' joins across the pool's threads, and the work a
# solve shares with the pool; the test command also builds and runs this under
# ThreadSanitizer.
has_add_test(test_planner test_planner_thread.cpp test_polish_paths.cpp test_parallel_solve.cpp)
target_link_libraries(test_planner PRIVATE has_ankle)
