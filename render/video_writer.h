// MP4 (H.264) videos of Images, encoded by an ffmpeg child process that reads raw RGB24
// frames from a pipe:
//   ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i -
//          -c:v libx264 -preset veryfast -pix_fmt yuv420p -movflags +faststart PARTIAL.mp4
// ffmpeg writes to a hidden staged file beside the target (files::StagedFile);
// finish() moves it onto the target only when ffmpeg exits with status 0 AND ffprobe
// reads back the expected width, height and frame count (ffmpeg exits 0 after a full
// disk truncated its file), so the target is either a complete video or untouched; a
// truncated file is reported with the folder's free space. Destroying an unfinished writer aborts: ffmpeg is killed and the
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

#include <memory>
#include <string>

#include "files/atomic_file.h"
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

  // Ends the stream, waits for ffmpeg, checks the file with ffprobe and moves the video
  // into place, together with `companion` (synced first, renamed right after: a file
  // that belongs with the video, e.g. its trajectory). Throws RenderError when no frame
  // was added, ffmpeg fails or its file is incomplete (nothing replaces anything then).
  void finish(files::StagedFile* companion = nullptr);

  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  void abort() noexcept;
  std::string wait_for_ffmpeg(int* status);  // returns ffmpeg's stderr
  std::string check_encoded_file() const;     // empty, or what ffprobe found wrong

  std::string path_, folder_, ffprobe_;
  std::unique_ptr<files::StagedFile> staged_;
  int width_, height_;
  double fps_;
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int stderr_fd_ = -1;
  int frames_ = 0;
  bool done_ = false;
};

}  // namespace has
