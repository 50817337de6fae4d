# has_sweep: parameter sweeps over scenarios. A manifest (a base scenario and axes)
# expands into a folder of case files and ordinary `hybrid-studio plan` (or `record`)
# job lines, run by a local process pool, GNU parallel or a Slurm job array; the
# results merge into one table. Lean like planning: no GL and no plotting library
# (merge's figures are drawn in app/, by hybrid-studio-gui).
add_library(has_sweep STATIC
  expand.cpp
  local_runner.cpp
  manifest.cpp
  merge_table.cpp
  sweep_folder.cpp)
target_include_directories(has_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_sweep PUBLIC has_app_planning has_scenario has_model PRIVATE has_files nlohmann_json::nlohmann_json)
target_compile_options(has_sweep PRIVATE ${HAS_WARNINGS})
