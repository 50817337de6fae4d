cmake_minimum_required(VERSION 3.25)
project(HybridActuatorStudio VERSION 0.1.0 LANGUAGES C CXX)

# Hybrid Actuator Studio: the pneumatic-electric ankle of Matsubara et al. (2011),
# its ILQG planner, and the tools around it. One library target per folder:
#   files/  files that appear whole or not at all (atomic writes, folder swaps)
#   model/  the plant (MJCF actuator callbacks, analytic reference model)
#   analysis/ torque spectra, crossover frequency, band shares, tracking error (plain series)
#   engine/ the optimal-control engine, independent of the plant (ILQG, FDDP, costs)
#   ankle/  the ankle as the engine's plant (back-ends, problem, search, planner request)
#   certify/ an independent certificate of optimality (direct transcription, IPOPT)
#   sim/    running plans on the MuJoCo plant (open loop, feedback, MPC), disturbances
#   scenario/ the scenario file (the task: start, target, weights, horizon, options)
#   plot/   PNG figures of trajectories (Fig. 3, Fig. 4 style)
#   render/ headless OSMesa pictures and ffmpeg videos of the ankle
#   app/    the command line on top of them (hybrid-studio, and hybrid-studio-gui for drawing)
#   sweep/  parameter sweeps: manifest, case files, job lines, local pool, merged table

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HAS_TSAN "Build with ThreadSanitizer" OFF)
option(HAS_ASAN "Build with AddressSanitizer and UndefinedBehaviorSanitizer (no recovery)" OFF)
option(HAS_BUILD_FUZZERS "Build the libFuzzer harnesses of tests/fuzz (clang; use with HAS_ASAN)" OFF)
option(HAS_BUILD_TESTS "Build the tests" ON)
option(HAS_BUILD_BENCHMARKS "Build the benchmarks" ON)

# Warnings are errors in the project's own code; third-party headers come in as SYSTEM.
set(HAS_WARNINGS -Wall -Wextra -Wpedantic -Werror)
if(HAS_TSAN AND HAS_ASAN)
  message(FATAL_ERROR "HAS_TSAN and HAS_ASAN cannot be combined: use two build folders")
endif()
# -g1 (line tables and functions, no variables) is all a sanitizer's stack trace needs,
# and compiled 16 to 37 % faster than -g in three of four units measured (docs/testing.md):
# the sanitizer builds are most of CI's time.
if(HAS_TSAN)
  add_compile_options(-fsanitize=thread -g1 -O1)
  add_link_options(-fsanitize=thread)
endif()
# Every finding stops the program (-fno-sanitize-recover=all), so a test that meets
# one fails; the LeakSanitizer suppressions (tests/lsan.supp) name only OSMesa's own.
if(HAS_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1 -O1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
# Coverage for libFuzzer in every library; the harnesses link -fsanitize=fuzzer.
if(HAS_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Debian's mujocoConfig.cmake names a qhull include directory that no package
# installs, which CMake rejects; use the library and headers directly instead.
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
add_library(mujoco::mujoco SHARED IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES
  IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

set(HAS_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(files)
add_subdirectory(model)
add_subdirectory(analysis)
add_subdirectory(engine)
add_subdirectory(ankle)
add_subdirectory(certify)
add_subdirectory(sim)
add_subdirectory(scenario)
add_subdirectory(plot)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(sweep)

if(HAS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HAS_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(HAS_BUILD_BENCHMARKS AND NOT HAS_TSAN AND NOT HAS_ASAN)
  add_subdirectory(bench)
endif()
