# The optimal-control engine: box QP, ILQG, optimality, back-ends, the escape
# strategy, feedback under model mismatch, and the paper's findings under our model.
has_add_test(test_engine
  test_box_qp.cpp
  test_ilqg.cpp
  test_optimality.cpp
  test_backends.cpp
  test_best_optimum.cpp
  test_feedback.cpp
  test_paper_findings.cpp)
target_link_libraries(test_engine PRIVATE has_engine)
