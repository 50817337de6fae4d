# Sweeps: the manifest and its expansion in process (test_sweep), and the sweep and
# merge commands run through hybrid-studio as a user would, GNU parallel included.
has_add_test(test_sweep test_manifest.cpp test_merge_table.cpp test_sweep_command.cpp)
target_link_libraries(test_sweep PRIVATE has_sweep nlohmann_json::nlohmann_json)
target_compile_definitions(test_sweep PRIVATE HAS_STUDIO_EXE="$<TARGET_FILE:hybrid-studio>")
add_dependencies(test_sweep hybrid-studio)


# A real one-node Slurm (munged, slurmctld, slurmd started and stopped by the script)
# runs a 20-task array of a sweep; about 40 s. Not in the sanitizer builds: the sweep
# code is the same there and their gtests cover it; the daemons' ports are fixed, so
# the entry takes a lock against itself.
if(NOT HAS_TSAN AND NOT HAS_ASAN)
  add_test(NAME SweepSlurm.ATwentyTaskArrayOnAOneNodeSlurmMergesTwentyOkRows
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/run_slurm_sweep.sh $<TARGET_FILE:hybrid-studio>)
  set_tests_properties(SweepSlurm.ATwentyTaskArrayOnAOneNodeSlurmMergesTwentyOkRows PROPERTIES
                       TIMEOUT 600 RESOURCE_LOCK one_node_slurm)
endif()
