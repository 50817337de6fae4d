has_add_test(test_model
  test_muscle.cpp
  test_reference_jacobians.cpp
  test_step_second_derivatives.cpp
  test_mujoco_agreement.cpp
  test_ankle_model.cpp)
target_link_libraries(test_model PRIVATE has_model)
