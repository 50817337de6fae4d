has_add_test(test_sim test_closed_loop.cpp test_control_law.cpp test_mpc_tracking.cpp)
target_link_libraries(test_sim PRIVATE has_sim)
