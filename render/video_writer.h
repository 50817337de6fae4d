// MP4 (H.264) videos of Images, encoded by an ffmpeg child process that reads raw RGB24
// frames from a pipe:
//   ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i -
//          -c:v libx264 -preset veryfast -pix_fmt yuv420p -movflags +faststart PARTIAL.mp4
// ffmpeg writes to a hidden partial file beside the target; finish() renames it onto
// the target only when ffmpeg exits with status 0, so the target is either a complete
// video or untouched. Destroying an unfinished writer aborts: ffmpeg is killed and the
// partial file deleted.
//
// Checked before ffmpeg starts, each a RenderError naming the problem: a size that is
// not positive or not even (yuv420p stores chroma at half resolution in both
// directions, so libx264 needs even width and height), a bad frame rate, no ffmpeg on
// PATH (the message says to install it), an output folder that does not exist, is not
// a folder or is not writable. ffmpeg's own failures carry its stderr.
//
// SIGPIPE: a write to a pipe whose reader died raises SIGPIPE, which would kill this
// process. Writes block SIGPIPE for the calling thread only (and discard the one they
// caused), then see EPIPE instead; the process-wide disposition is left alone.
#pragma once

#include <sys/types.h>

#include <string>

#include "render/image.h"
#include "render/render_error.h"

namespace has {

// The first executable regular file called `program` in the folders of $PATH
// (glibc's default search path when PATH is unset); empty when there is none.
std::string find_on_path(const std::string& program);

class VideoWriter {
 public:
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // The frame must have the writer's size. Throws RenderError (then the writer is
  // aborted) when ffmpeg has stopped reading, with ffmpeg's stderr.
  void add_frame(const Image& frame);

  // Ends the stream, waits for ffmpeg and moves the video into place. Throws
  // RenderError when no frame was added or ffmpeg fails (nothing is left behind).
  void finish();

  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  void abort() noexcept;
  std::string wait_for_ffmpeg(int* status);  // returns ffmpeg's stderr

  std::string path_, partial_;
  int width_, height_;
  double fps_;
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int stderr_fd_ = -1;
  int frames_ = 0;
  bool done_ = false;
};

}  // namespace has
