has_add_test(test_sim test_closed_loop.cpp)
target_link_libraries(test_sim PRIVATE has_sim)
