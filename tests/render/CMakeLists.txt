# test_render: pictures of the ankle (where the link is, how the state colours the
# muscles, strings and motor, ghosts, overlays), PNG files and MP4 videos. All of it
# runs headless (OSMesa); the video tests need ffmpeg and ffprobe on PATH.
has_add_test(test_render
  test_ankle_scene.cpp
  test_frame_renderer.cpp
  test_overlay.cpp
  test_backdrop.cpp
  test_image_io.cpp
  test_video_writer.cpp)
target_link_libraries(test_render PRIVATE has_render)
