# ClosedLoop's cases share one whole plan of the paper's Case 1 (test_closed_loop.cpp).
has_add_test(test_sim test_closed_loop.cpp test_control_law.cpp test_mpc_tracking.cpp
             ONE_PROCESS_SUITES ClosedLoop)
target_link_libraries(test_sim PRIVATE has_sim)
