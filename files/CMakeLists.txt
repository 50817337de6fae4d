# has_files: files that appear whole or not at all (a unique temporary beside the
# target, fsync of file and folder, rename), and folders whose files are replaced as
# one. The bottom layer: it knows nothing of the plant, so the scenario file, the
# renderer's videos and the command line's outputs can all use the one implementation.
add_library(has_files STATIC
  atomic_file.cpp
  atomic_folder.cpp)
target_include_directories(has_files PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(has_files PRIVATE ${HAS_WARNINGS})
