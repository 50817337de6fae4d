// MP4 videos through ffmpeg: a readable H.264 file of the right size and length, and
// clear errors that leave nothing behind.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <optional>

#include "render/frame_renderer.h"
#include "render/video_writer.h"
#include "render_test_support.h"

namespace has {
namespace {

std::string run(const std::string& command) {
  std::string out;
  if (FILE* f = popen(command.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, f)) out += buf;
    pclose(f);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

Image solid(int w, int h, unsigned char v) {
  return Image{w, h, std::vector<unsigned char>(static_cast<std::size_t>(w) * h * 3, v)};
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const RenderError& e) {
    return e.what();
  }
  return "";
}

// Sets PATH for the lifetime of the object.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& value) {
    if (const char* old = std::getenv("PATH")) old_ = old;
    setenv("PATH", value.c_str(), 1);
  }
  ~ScopedPath() {
    if (old_) setenv("PATH", old_->c_str(), 1);
    else unsetenv("PATH");
  }

 private:
  std::optional<std::string> old_;
};

void write_script(const std::filesystem::path& path, const std::string& body) {
  std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
  chmod(path.c_str(), 0755);
}

TEST(VideoWriter, WritesH264OfTheRightSizeAndFrameCount) {
  ASSERT_FALSE(find_on_path("ffprobe").empty()) << "ffprobe is not installed (scripts/setup.sh installs ffmpeg)";
  const auto dir = test::scratch_dir("video");
  const std::string path = (dir / "swing.mp4").string();
  test::Plant p;
  AnkleRenderer r(p.m.get(), 320, 240);
  {
    VideoWriter video(path, 320, 240, 30);
    for (int k = 0; k < 30; ++k) {
      p.set(0.8 * std::sin(k / 30.0 * 6.283), 0.5 + 0.5 * std::sin(k / 5.0), 0.3, 0.2);
      video.add_frame(r.render(p.d.get()));
    }
    EXPECT_EQ(video.frames(), 30);
    EXPECT_FALSE(std::filesystem::exists(path)) << "the target appears only on finish()";
    video.finish();
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(test::count_files(dir), 1) << "a partial file was left behind";
  const std::string probe =
      run("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
          "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" + path + "'");
  EXPECT_EQ(probe, "h264,320,240,30");
}

TEST(VideoWriter, MissingFfmpegSaysToInstallIt) {
  const auto dir = test::scratch_dir("no-ffmpeg");
  const auto empty = dir / "empty-bin";
  std::filesystem::create_directories(empty);
  const std::string path = (dir / "out.mp4").string();
  std::string message;
  {
    ScopedPath scoped(empty.string());
    message = error_of([&] { VideoWriter v(path, 320, 240, 30); });
  }
  EXPECT_NE(message.find("ffmpeg was not found on PATH"), std::string::npos) << message;
  EXPECT_NE(message.find("install ffmpeg"), std::string::npos) << message;
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_FALSE(find_on_path("ffmpeg").empty()) << "PATH was not restored";
  EXPECT_EQ(test::count_files(dir), 1);  // just empty-bin
}

TEST(VideoWriter, UnwritableOutputFolderIsReportedBeforeStarting) {
  const auto dir = test::scratch_dir("bad-folder");
  const std::string missing = (dir / "nope" / "out.mp4").string();
  std::string message = error_of([&] { VideoWriter v(missing, 320, 240, 30); });
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  EXPECT_NE(message.find((dir / "nope").string()), std::string::npos) << message;

  std::ofstream(dir / "plain-file") << "x";
  const std::string under_file = (dir / "plain-file" / "out.mp4").string();
  message = error_of([&] { VideoWriter v(under_file, 320, 240, 30); });
  EXPECT_NE(message.find("is not a folder"), std::string::npos) << message;

  if (geteuid() != 0) {  // root may write anywhere
    const auto locked = dir / "locked";
    std::filesystem::create_directories(locked);
    chmod(locked.c_str(), 0555);
    message = error_of([&] { VideoWriter v((locked / "out.mp4").string(), 320, 240, 30); });
    EXPECT_NE(message.find("is not writable"), std::string::npos) << message;
    chmod(locked.c_str(), 0755);
    EXPECT_EQ(test::count_files(locked), 0);
  }
  EXPECT_EQ(test::count_files(dir), geteuid() != 0 ? 2 : 1);
}

TEST(VideoWriter, OddOrBadSizeAndRateAreRefused) {
  const auto dir = test::scratch_dir("odd");
  const std::string path = (dir / "out.mp4").string();
  std::string message = error_of([&] { VideoWriter v(path, 321, 240, 30); });
  EXPECT_NE(message.find("must be even"), std::string::npos) << message;
  EXPECT_NE(message.find("321x240"), std::string::npos) << message;
  EXPECT_NE(error_of([&] { VideoWriter v(path, 320, 239, 30); }).find("even"), std::string::npos);
  EXPECT_NE(error_of([&] { VideoWriter v(path, 0, 240, 30); }).find("positive"), std::string::npos);
  EXPECT_NE(error_of([&] { VideoWriter v(path, 320, 240, 0); }).find("frame rate"), std::string::npos);
  EXPECT_EQ(test::count_files(dir), 0);
}

TEST(VideoWriter, WrongFrameSizeIsRefused) {
  const auto dir = test::scratch_dir("frame-size");
  const std::string path = (dir / "out.mp4").string();
  {
    VideoWriter v(path, 64, 48, 10);
    const std::string message = error_of([&] { v.add_frame(solid(32, 48, 9)); });
    EXPECT_NE(message.find("32x48"), std::string::npos) << message;
    v.add_frame(solid(64, 48, 9));
    v.finish();
  }
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(test::count_files(dir), 1);
}

TEST(VideoWriter, AbandonedWriterKillsFfmpegAndDeletesThePartialFile) {
  const auto dir = test::scratch_dir("abandon");
  const std::string path = (dir / "out.mp4").string();
  {
    VideoWriter v(path, 64, 48, 10);
    for (int k = 0; k < 5; ++k) v.add_frame(solid(64, 48, static_cast<unsigned char>(k * 40)));
  }
  EXPECT_EQ(test::count_files(dir), 0);
  // Finishing with no frames is an error, and also leaves nothing.
  {
    VideoWriter v(path, 64, 48, 10);
    EXPECT_NE(error_of([&] { v.finish(); }).find("no frames"), std::string::npos);
  }
  EXPECT_EQ(test::count_files(dir), 0);
}

TEST(VideoWriter, FfmpegFailureCarriesItsMessages) {
  const auto dir = test::scratch_dir("ffmpeg-fails");
  const auto bin = dir / "bin";
  std::filesystem::create_directories(bin);
  const auto out = dir / "out";
  std::filesystem::create_directories(out);
  const std::string path = (out / "out.mp4").string();
  // An "ffmpeg" that reads everything, complains and fails.
  write_script(bin / "ffmpeg", "cat > /dev/null\necho 'Unknown encoder libx264 (fake)' >&2\nexit 3");
  {
    ScopedPath scoped(bin.string() + ":/usr/bin:/bin");
    VideoWriter v(path, 64, 48, 10);
    v.add_frame(solid(64, 48, 1));
    const std::string message = error_of([&] { v.finish(); });
    EXPECT_NE(message.find("status 3"), std::string::npos) << message;
    EXPECT_NE(message.find("Unknown encoder libx264 (fake)"), std::string::npos) << message;
  }
  EXPECT_EQ(test::count_files(out), 0);

  // An "ffmpeg" that dies at once: writing frames meets a closed pipe. SIGPIPE must
  // not kill the test, and the error says what ffmpeg said.
  write_script(bin / "ffmpeg", "echo 'cannot open display (fake)' >&2\nexit 1");
  {
    ScopedPath scoped(bin.string() + ":/usr/bin:/bin");
    VideoWriter v(path, 640, 480, 10);
    std::string message;
    for (int k = 0; k < 20 && message.empty(); ++k)
      message = error_of([&] { v.add_frame(solid(640, 480, 5)); });
    EXPECT_NE(message.find("ffmpeg stopped reading"), std::string::npos) << message;
    EXPECT_NE(message.find("cannot open display (fake)"), std::string::npos) << message;
  }
  EXPECT_EQ(test::count_files(out), 0);
}

TEST(VideoWriter, FindOnPathLooksOnlyAtExecutableFiles) {
  const auto dir = test::scratch_dir("path");
  std::filesystem::create_directories(dir / "a" / "tool");  // a folder, not a program
  std::ofstream(dir / "b" / "tool");                         // b does not exist: no file
  std::filesystem::create_directories(dir / "c");
  write_script(dir / "c" / "tool", "exit 0");
  ScopedPath scoped((dir / "a").string() + ":" + (dir / "b").string() + ":" + (dir / "c").string());
  EXPECT_EQ(find_on_path("tool"), (dir / "c" / "tool").string());
  EXPECT_EQ(find_on_path("no-such-tool"), "");
}

}  // namespace
}  // namespace has
