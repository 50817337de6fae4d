# The optimal-control engine: box QP, ILQG, optimality, back-ends, the escape
# strategy, feedback under model mismatch, and the paper's findings under our model.
has_add_test(test_engine
  test_box_qp.cpp
  test_cholesky.cpp
  test_free_block_cholesky.cpp
  test_ilqg.cpp
  test_optimality.cpp
  test_backends.cpp
  test_best_optimum.cpp
  test_feedback.cpp
  test_paper_findings.cpp
  test_tracking.cpp
  test_schedule_polish.cpp
  test_workspace.cpp)
target_link_libraries(test_engine PRIVATE has_ankle)

# The engine against a plant it has never seen (a linear double integrator, LQR in
# closed form): it links has_engine alone, so the engine cannot lean on the ankle.
has_add_test(test_generic_engine test_double_integrator.cpp)
target_link_libraries(test_generic_engine PRIVATE has_engine)

# engine/ includes nothing of the ankle or of any layer above it, and links no plant.
get_target_property(HAS_ENGINE_LINKS has_engine LINK_LIBRARIES)
foreach(dependency IN LISTS HAS_ENGINE_LINKS)
  if(dependency MATCHES "^has_")
    message(FATAL_ERROR "has_engine must link no project library, but links ${dependency}")
  endif()
endforeach()
add_test(NAME Engine.IncludesNothingOfThePlant
         COMMAND bash -c "! grep -rnE '#include \"(ankle|model|scenario|sim|app|certify|render|plot|files)/' '${PROJECT_SOURCE_DIR}/engine'")
