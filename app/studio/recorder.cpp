#include "app/studio/recorder.h"

#include <algorithm>
#include <cmath>

#include "app/studio/session.h"

namespace has::studio {

void StudioRecorder::start(const std::string& path, int width, int height, double fps) {
  width_ = std::max(2, width - width % 2);  // H.264 in yuv420p needs even sizes
  height_ = std::max(2, height - height % 2);
  writer_ = std::make_unique<VideoWriter>(path, width_, height_, fps);
  path_ = absolute_path(path);
  fps_ = fps;
  first_ = true;
  elapsed_ = 0.0;
  written_ = 0;
}

int StudioRecorder::frames_due(double sim_time) {
  if (!writer_) return 0;
  if (first_) {
    first_ = false;
    last_time_ = sim_time;
    return 1;
  }
  // A restarted trial jumps back in time: the video carries on from where it was.
  elapsed_ += std::max(0.0, sim_time - last_time_);
  last_time_ = sim_time;
  const long target = static_cast<long>(std::floor(elapsed_ * fps_ + 1e-9)) + 1;
  // A long stall (a slow frame at high speed) repeats a few frames, not hundreds.
  return static_cast<int>(std::clamp(target - written_, 0L, 5L));
}

void StudioRecorder::add(const Image& frame, int copies) {
  for (int i = 0; i < copies && writer_; ++i) {
    writer_->add_frame(frame);
    ++written_;
  }
}

std::string StudioRecorder::finish() {
  if (!writer_) return {};
  std::unique_ptr<VideoWriter> writer = std::move(writer_);
  const long frames = written_;
  writer->finish();
  return "wrote " + path_ + " (" + std::to_string(frames) + " frames)";
}

std::string StudioRecorder::status_text() const {
  if (!writer_) return {};
  return "recording " + path_ + ": " + std::to_string(written_) + " frames";
}

}  // namespace has::studio
