# Google Benchmarks of the engine: the dynamics pieces, one ILQG iteration, one whole
# solve and the default plan (plan_best) on the paper's problem. See docs/benchmarks.md.
find_package(benchmark REQUIRED)

add_executable(bench_engine
  bench_pieces.cpp
  bench_ilqg.cpp
  bench_plan.cpp)
target_compile_options(bench_engine PRIVATE ${HAS_WARNINGS})
target_link_libraries(bench_engine PRIVATE has_ankle benchmark::benchmark_main)

# The live tool: one warm-started MPC re-plan, and headless frames and video.
add_executable(bench_studio
  bench_mpc.cpp
  bench_render.cpp)
target_compile_options(bench_studio PRIVATE ${HAS_WARNINGS})
target_link_libraries(bench_studio PRIVATE has_sim has_render benchmark::benchmark_main)

# The optimality benchmark: default plans against the IPOPT certificate on seeded
# random scenarios (scripts/optimality.sh runs it; docs/optimality.md has the table).
add_executable(optimality_suite optimality_suite.cpp)
target_compile_options(optimality_suite PRIVATE ${HAS_WARNINGS})
target_link_libraries(optimality_suite PRIVATE has_app CLI11::CLI11)

# The IPOPT certificate on the paper's twelve runs (docs/certificate.md).
add_executable(bench_certify bench_certify.cpp)
target_compile_options(bench_certify PRIVATE ${HAS_WARNINGS})
target_link_libraries(bench_certify PRIVATE has_app benchmark::benchmark_main)

# The soak: an hour of simulated MPC in the studio's live simulation, memory sampled
# every simulated minute (issue 9; docs/benchmarks.md).
add_executable(bench_soak bench_soak.cpp)
target_compile_options(bench_soak PRIVATE ${HAS_WARNINGS})
target_link_libraries(bench_soak PRIVATE has_studio_core benchmark::benchmark_main)

# The mode-schedule polish on the paper's twelve runs: plan cost before and after
# against the certificate's best, and wall times (docs/optimality.md).
add_executable(paper_polish_report paper_polish_report.cpp)
target_compile_options(paper_polish_report PRIVATE ${HAS_WARNINGS})
target_link_libraries(paper_polish_report PRIVATE has_ankle benchmark::benchmark)

# MPC's line-search and iteration settings judged in closed loop on the paper's twelve
# runs under four disturbances: executed cost and re-plan times (docs/benchmarks.md).
add_executable(mpc_settings_report mpc_settings_report.cpp)
target_compile_options(mpc_settings_report PRIVATE ${HAS_WARNINGS})
target_link_libraries(mpc_settings_report PRIVATE has_sim benchmark::benchmark)
