has_add_test(test_scenario test_scenario.cpp test_run_settings.cpp test_random_scenario.cpp
  test_reference.cpp)
target_link_libraries(test_scenario PRIVATE has_scenario)
