find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per layer; each registers its cases with ctest.
function(has_add_test name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${HAS_WARNINGS})
  target_compile_definitions(${name} PRIVATE HAS_ASSET_DIR="${HAS_ASSET_DIR}"
                                             HAS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(model)
add_subdirectory(engine)
add_subdirectory(certify)
add_subdirectory(scenario)
add_subdirectory(plot)
add_subdirectory(app)
add_subdirectory(render)
add_subdirectory(sim)
add_subdirectory(planner)
add_subdirectory(studio)

# scripts/setup.sh names the package of every program the tests and scripts call
# (a fresh Debian 12 has none of them; recommended packages are not installed).
add_test(NAME SetupScript.NamesThePackageOfEveryProgramTheTestsCall
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_package_list.sh ${PROJECT_SOURCE_DIR})
