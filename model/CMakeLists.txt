# The plant: the MJCF actuator callbacks and the analytic reference model.
add_library(has_model STATIC
  actuator_set.cpp
  actuator_callbacks.cpp
  ankle_model.cpp
  mujoco_messages.cpp
  muscle.cpp
  plant_parameters.cpp
  reference_dynamics.cpp
  step_second_derivatives.cpp
  string_margins.cpp)
target_include_directories(has_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_model PUBLIC mujoco::mujoco Eigen3::Eigen)
target_compile_definitions(has_model PRIVATE HAS_ASSET_DIR="${HAS_ASSET_DIR}")
target_compile_options(has_model PRIVATE ${HAS_WARNINGS})
