// `hybrid-studio record` and `screenshot` as a user runs them: an H.264 MP4 that
// ffprobe reads with the scenario's size and frame count, the executed trajectory
// beside it, a PNG of the requested size, and clear failures that leave no file.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "test_support.h"

namespace has {
namespace {

namespace fs = std::filesystem;
using test::lines_of;
using test::quoted;
using test::read_text;
using test::split;
using test::studio;
using test::TempFolder;
using test::write_text;

const std::string kScenario = std::string(HAS_APP_DATA_DIR) + "/short_record.json";

std::string ffprobe(const std::string& video) {
  const std::string command = "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                              "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " +
                              quoted(video);
  std::string output;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[256];
    while (fgets(buffer, sizeof buffer, pipe)) output += buffer;
    pclose(pipe);
  }
  return output;
}

// Width and height from a PNG's IHDR chunk.
std::pair<int, int> png_size(const std::string& path) {
  const std::string bytes = read_text(path);
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

TEST(RecordCommand, WritesAnH264VideoAndTheExecutedTrajectory) {
  TempFolder tmp;
  const std::string video = tmp / "run.mp4";
  const auto run = studio("record " + quoted(kScenario) + " --out " + quoted(video), tmp);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(ffprobe(video), "h264,160,120,20\n");  // 1.0 s at 20 frames per second
  const std::vector<std::string> rows = lines_of(read_text(tmp / "run.csv"));
  ASSERT_EQ(rows.size(), 102u);  // header, 100 control steps, the final state
  EXPECT_EQ(rows[0], std::string(test::kCsvHeader) + ",disturbance");
  int pushed = 0;
  for (std::size_t k = 1; k + 1 < rows.size(); ++k) {
    const std::vector<std::string> cells = split(rows[k], ',');
    ASSERT_EQ(cells.size(), 14u) << rows[k];
    const double t = std::strtod(cells[0].c_str(), nullptr), torque = std::strtod(cells[13].c_str(), nullptr);
    EXPECT_NEAR(t, (k - 1) * 0.01, 1e-12);
    const bool in_push = t > 0.3 - 1e-9 && t < 0.35 - 1e-9;
    EXPECT_EQ(torque, in_push ? 4.0 : 0.0) << "t = " << t;
    pushed += in_push;
  }
  EXPECT_EQ(pushed, 5);
  EXPECT_EQ(split(rows.back(), ',')[6], "");  // no control after the final state
  EXPECT_FALSE(fs::exists(tmp / "run.mp4.partial"));
}

// ffmpeg exits 0 after a full disk truncated its file ("moov atom not found"). The
// old record renamed that file over the good video and then failed on the CSV; now
// ffprobe's check fails first and the good pair stays as it was. A fake ffmpeg that
// writes a truncated file and exits 0 stands in for the full disk.
TEST(RecordCommand, ATruncatedVideoReplacesNothing) {
  TempFolder tmp;
  const std::string video = tmp / "run.mp4";
  ASSERT_EQ(studio("record " + quoted(kScenario) + " --out " + quoted(video), tmp).exit_code, 0);
  const std::string good_video = read_text(video), good_csv = read_text(tmp / "run.csv");
  fs::create_directories(tmp / "fake_bin");
  write_text(tmp / "fake_bin/ffmpeg",
             "#!/bin/sh\ncat > /dev/null\nfor last; do :; done\nprintf 'ftypisom, then the disk was full' > \"$last\"\nexit 0\n");
  fs::permissions(tmp / "fake_bin/ffmpeg", fs::perms::owner_all);
  const std::string path = "PATH=" + quoted(tmp / "fake_bin") + ":\"$PATH\" ";
  const auto run = studio("record " + quoted(kScenario) + " --out " + quoted(video), tmp, path);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("its file is not the complete video"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("expected width,height,frames 160,120,20"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("KiB free"), std::string::npos) << run.err;
  EXPECT_EQ(read_text(video), good_video);
  EXPECT_EQ(read_text(tmp / "run.csv"), good_csv);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(tmp.path())) left.push_back(e.path().filename());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"_stderr.txt", "_stdout.txt", "fake_bin", "run.csv", "run.mp4"}));
}

TEST(RecordCommand, WithoutFfmpegFailsNamingItAndLeavesNothing) {
  TempFolder tmp;
  const std::string video = tmp / "run.mp4";
  fs::create_directories(tmp / "empty_bin");
  const std::string command = "PATH=" + quoted(tmp / "empty_bin") + " " + quoted(HAS_STUDIO_EXE) +
                              " record " + quoted(kScenario) + " --out " + quoted(video) + " 2>" +
                              quoted(tmp / "err.txt");
  const int status = std::system(command.c_str());
  EXPECT_NE(status, 0);
  EXPECT_NE(read_text(tmp / "err.txt").find("ffmpeg"), std::string::npos) << read_text(tmp / "err.txt");
  EXPECT_FALSE(fs::exists(video));
  EXPECT_FALSE(fs::exists(tmp / "run.csv"));
}

TEST(RecordCommand, UnwritableFolderIsNamed) {
  TempFolder tmp;
  write_text(tmp / "a_file", "x");
  const std::string video = tmp / "a_file/run.mp4";
  const auto run = studio("record " + quoted(kScenario) + " --out " + quoted(video), tmp);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find(tmp / "a_file"), std::string::npos) << run.err;
}

TEST(RecordCommand, OddPictureSizeIsRefusedByTheScenario) {
  TempFolder tmp;
  write_text(tmp / "odd.json", R"({"width": 161})");
  const auto run = studio("record " + quoted(tmp / "odd.json") + " --out " + quoted(tmp / "x.mp4"), tmp);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("field \"width\""), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(tmp / "x.mp4"));
}

TEST(ScreenshotCommand, WritesAPngOfTheSceneAtTheRequestedTime) {
  TempFolder tmp;
  const auto start = studio("screenshot " + quoted(kScenario) + " --out " + quoted(tmp / "start.png"), tmp);
  ASSERT_EQ(start.exit_code, 0) << start.err;
  EXPECT_EQ(png_size(tmp / "start.png"), std::make_pair(160, 120));
  std::string later = read_text(kScenario);
  later.replace(later.rfind('}'), 1, R"(, "time_s": 0.45})");
  write_text(tmp / "later.json", later);
  const auto moved = studio("screenshot " + quoted(tmp / "later.json") + " --out " + quoted(tmp / "later.png"), tmp);
  ASSERT_EQ(moved.exit_code, 0) << moved.err;
  EXPECT_NE(read_text(tmp / "start.png"), read_text(tmp / "later.png"));  // the joint has moved
}

}  // namespace
}  // namespace has
