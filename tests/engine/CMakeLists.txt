has_add_test(test_engine
  test_box_qp.cpp
  test_ilqg.cpp
  test_optimality.cpp)
target_link_libraries(test_engine PRIVATE has_engine)
