# has_render: headless pictures and videos of the ankle. MuJoCo draws the MJCF
# through an OSMesa (software OpenGL) context, so nothing here needs a GPU or a
# display; frames go to PNG (libpng) or to an MP4 through an ffmpeg child process.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

add_library(has_render STATIC
  offscreen_context.cpp
  ankle_scene.cpp
  overlay.cpp
  overlay_text.cpp
  backdrop.cpp
  frame_renderer.cpp
  image_io.cpp
  video_writer.cpp)
target_include_directories(has_render PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa is public: the renderer's callers (the studio) issue GL calls into the
# same context. libpng stays private (image_io.h does not expose it). Do not add
# libGL here: MuJoCo picks the first GL platform library it finds in the process.
target_link_libraries(has_render
  PUBLIC has_model has_files mujoco::mujoco PkgConfig::OSMESA
  PRIVATE PNG::PNG)
target_compile_features(has_render PUBLIC cxx_std_20)
target_compile_options(has_render PRIVATE ${HAS_WARNINGS})
