# test_app: the app/ functions in-process (trajectory.csv and summary.json read back
# bit for bit, the number format, atomic writes, output folders) and the
# hybrid-studio executable run as a user would (plan, bad inputs, reproduce).
# Scenario files for the executable live in tests/data; every test writes into a
# temporary folder of its own and removes it.
has_add_test(test_app
  test_certify_command.cpp
  test_output_files.cpp
  test_plan_figure.cpp
  test_plan_files.cpp
  test_record_command.cpp
  test_studio_command.cpp
  test_tracking_figure.cpp
  test_tracking_plan.cpp
  test_tracking_study.cpp
  # Suites whose cases share one plan or study per process (test_plan_files.cpp,
  # test_tracking_study.cpp).
  ONE_PROCESS_SUITES PlanTrajectoryCsv PlanSummaryJson PlanSpectraCsv WritePlanFiles
                     TrackingStudyTest)
target_link_libraries(test_app PRIVATE has_app nlohmann_json::nlohmann_json)
# has_add_test's HAS_TEST_DATA_DIR is the calling folder's data/ (tests/app/data);
# the shared scenario files are in tests/data.
target_compile_definitions(test_app PRIVATE HAS_STUDIO_EXE="$<TARGET_FILE:hybrid-studio>"
                                            HAS_APP_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_dependencies(test_app hybrid-studio)

# The planning executable links no GL or plotting library (issue 12, item 4).
add_test(NAME LeanPlanning.HybridStudioLinksNoGlOrPlottingLibrary
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/check_lean_executable.sh $<TARGET_FILE:hybrid-studio>)
