# test_plot: behaviour of has::plot::write_png (image size, colours where
# expected, shaded bands, validation errors, atomic writes).
find_package(GTest REQUIRED)
find_package(PNG REQUIRED)

add_executable(test_plot test_figure.cpp)
target_link_libraries(test_plot PRIVATE has_plot GTest::gtest_main PNG::PNG)
target_compile_options(test_plot PRIVATE ${HAS_WARNINGS})

include(GoogleTest)
# Tests write under HAS_PLOT_TEST_DIR (one subdirectory each, so ctest -j is
# safe). The discovery timeout is generous, as for the other test
# executables: listing the tests can be slow on a loaded build machine.
gtest_discover_tests(test_plot
  DISCOVERY_TIMEOUT 60
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES ENVIRONMENT "HAS_PLOT_TEST_DIR=${CMAKE_CURRENT_BINARY_DIR}/out")
