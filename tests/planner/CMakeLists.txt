# The planner thread and the polishes' joins across the pool's threads; the test
# command also builds and runs this under ThreadSanitizer.
has_add_test(test_planner test_planner_thread.cpp test_polish_paths.cpp)
target_link_libraries(test_planner PRIVATE has_ankle)
