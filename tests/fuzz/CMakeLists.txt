# libFuzzer harnesses (clang, -DHAS_BUILD_FUZZERS=ON -DHAS_ASAN=ON; scripts/fuzz.sh builds
# and runs them). Each reads one input and stops (abort) on a broken invariant; the
# sanitizers stop it on memory errors and undefined behaviour.
function(has_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${HAS_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# The scenario parser: parse -> save -> parse gives the same scenario, bit for bit.
has_add_fuzzer(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE has_scenario)

# The studio's session-script parser (app/studio/session_script.h).
has_add_fuzzer(fuzz_session_script fuzz_session_script.cpp)
target_link_libraries(fuzz_session_script PRIVATE has_studio_core)

# MJCF loading through load_ankle_model: accepted models pass every check.
has_add_fuzzer(fuzz_mjcf fuzz_mjcf.cpp)
target_link_libraries(fuzz_mjcf PRIVATE has_model)
