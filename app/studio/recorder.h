// The studio's Record button: an MP4 of the 3D view through the same VideoWriter as the
// headless `record` command. Frames are paced by simulated time, one per 1/fps of it as
// `record` does, so a video plays at the speed of the simulation whatever the render
// loop's frame rate: a fast loop skips frames, a slow one repeats them, a pause adds
// none. The size is fixed when recording starts (the view's size then, made even).
#pragma once

#include <memory>
#include <string>

#include "render/image.h"
#include "render/video_writer.h"

namespace has::studio {

class StudioRecorder {
 public:
  // Throws RenderError (no ffmpeg, a bad folder, ...): then nothing is recording.
  void start(const std::string& path, int width, int height, double fps);
  bool active() const { return static_cast<bool>(writer_); }
  int width() const { return width_; }
  int height() const { return height_; }

  // Video frames due now that the simulation is at `sim_time` (0 while paused).
  int frames_due(double sim_time);
  void add(const Image& frame, int copies);
  // Ends the video; returns "wrote PATH (N frames)". Throws RenderError.
  std::string finish();
  std::string status_text() const;
  void abort() { writer_.reset(); }  // drops the video (the writer deletes its partial file)

 private:
  std::unique_ptr<VideoWriter> writer_;
  std::string path_;
  int width_ = 0, height_ = 0;
  double fps_ = 30.0;
  bool first_ = true;
  double last_time_ = 0.0, elapsed_ = 0.0;
  long written_ = 0;
};

}  // namespace has::studio
