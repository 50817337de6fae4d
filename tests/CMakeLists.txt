find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per layer; each registers its cases with ctest, one process per
# case, except the suites named after ONE_PROCESS_SUITES: their cases share a fixture
# built once per process (a whole plan or study, about a minute under ASan), so each
# such suite is one ctest entry, "Suite.AllCasesInOneProcess", whose gtest output
# names any failing case.
#   has_add_test(name source... [ONE_PROCESS_SUITES suite...])
function(has_add_test name)
  cmake_parse_arguments(ARG "" "" "ONE_PROCESS_SUITES" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_compile_options(${name} PRIVATE ${HAS_WARNINGS})
  target_compile_definitions(${name} PRIVATE HAS_ASSET_DIR="${HAS_ASSET_DIR}"
                                             HAS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  set(others "")
  if(ARG_ONE_PROCESS_SUITES)
    list(JOIN ARG_ONE_PROCESS_SUITES ".*:" joined)
    set(others "-${joined}.*")
  endif()
  foreach(suite IN LISTS ARG_ONE_PROCESS_SUITES)
    add_test(NAME ${suite}.AllCasesInOneProcess COMMAND ${name} --gtest_filter=${suite}.*)
  endforeach()
  if(HAS_ASAN)
    # The environment of every test and of the programs it starts (hybrid-studio).
    set(environment
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;ASAN_OPTIONS=detect_leaks=1:abort_on_error=0")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "${others}"
                         PROPERTIES ENVIRONMENT "${environment}")
    foreach(suite IN LISTS ARG_ONE_PROCESS_SUITES)
      set_tests_properties(${suite}.AllCasesInOneProcess PROPERTIES ENVIRONMENT "${environment}")
    endforeach()
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${others}")
  endif()
endfunction()

add_subdirectory(files)
add_subdirectory(model)
add_subdirectory(engine)
add_subdirectory(certify)
add_subdirectory(scenario)
add_subdirectory(plot)
add_subdirectory(analysis)
add_subdirectory(app)
add_subdirectory(render)
add_subdirectory(sim)
add_subdirectory(planner)
add_subdirectory(studio)
add_subdirectory(sweep)

# scripts/setup.sh names the package of every program the tests and scripts call
# (a fresh Debian 12 has none of them; recommended packages are not installed).
add_test(NAME SetupScript.NamesThePackageOfEveryProgramTheTestsCall
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_package_list.sh ${PROJECT_SOURCE_DIR})

# The planner-thread tests under ThreadSanitizer, from this ctest: the entry builds
# them in build-tsan/ beside the sources (incrementally; configured on first use) and
# runs them with halt_on_error, so an unlocked publish fails ctest itself, not only
# scripts/test.sh. Not registered inside a sanitizer build (no nesting).
if(NOT HAS_TSAN AND NOT HAS_ASAN)
  add_test(NAME PlannerThread.TestsPassUnderThreadSanitizer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/run_tsan_planner_tests.sh
                   ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/build-tsan)
  set_tests_properties(PlannerThread.TestsPassUnderThreadSanitizer PROPERTIES TIMEOUT 2400)
endif()
