# has_plot: PNG figures (line series, markers, shaded spans) drawn headlessly
# with MathGL. MathGL is an implementation detail: it is linked privately and
# none of its headers appear in plot/figure.h.

find_package(MathGL2 8 REQUIRED)

# Link libmgl.so by path instead of through the imported target `mgl` that
# MathGL2Config.cmake defines: on Debian 12 that target's interface lists
# /usr/lib/x86_64-linux-gnu/libltdl.so, which only exists with libltdl-dev
# installed, so linking through it fails with "No rule to make target".
# libmgl.so carries its own DT_NEEDED entries, so nothing else is required.
find_library(HAS_MATHGL_LIBRARY NAMES mgl HINTS ${MathGL2_LIBRARIES_DIRS} REQUIRED)

add_library(has_plot STATIC figure.cpp figure.h)
# The repository root, so users write #include "plot/figure.h".
get_filename_component(HAS_PLOT_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
target_include_directories(has_plot PUBLIC ${HAS_PLOT_ROOT})
# SYSTEM: MathGL's headers are not warning-clean (unknown OpenMP pragmas,
# misleading indentation) and must not trip -Werror.
target_include_directories(has_plot SYSTEM PRIVATE ${MathGL2_INCLUDE_DIRS})
target_link_libraries(has_plot PRIVATE ${HAS_MATHGL_LIBRARY})
target_compile_features(has_plot PUBLIC cxx_std_20)
target_compile_options(has_plot PRIVATE ${HAS_WARNINGS})
