// PNG files: the right size and pixels, written atomically, errors naming the path.
#include <gtest/gtest.h>

#include <fstream>

#include "render/image_io.h"
#include "render_test_support.h"

namespace has {
namespace {

Image gradient(int w, int h) {
  Image img{w, h, std::vector<unsigned char>(static_cast<std::size_t>(w) * h * 3)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      unsigned char* p = img.at(x, y);
      p[0] = static_cast<unsigned char>(x * 255 / (w - 1));
      p[1] = static_cast<unsigned char>(y * 255 / (h - 1));
      p[2] = 77;
    }
  return img;
}

// Width and height from the IHDR chunk, which must come first.
std::pair<int, int> png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[24] = {};
  in.read(reinterpret_cast<char*>(b), sizeof b);
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(sig, sig + 8, b)) << path << " is not a PNG";
  EXPECT_TRUE(std::equal(b + 12, b + 16, "IHDR"));
  auto be = [&](int at) { return (b[at] << 24) | (b[at + 1] << 16) | (b[at + 2] << 8) | b[at + 3]; };
  return {be(16), be(20)};
}

TEST(ImageIo, WritesAPngOfTheRightSizeAndPixels) {
  const auto dir = test::scratch_dir("png");
  const std::string path = (dir / "frame.png").string();
  const Image img = gradient(321, 123);
  write_png(img, path);
  EXPECT_EQ(png_size(path), std::make_pair(321, 123));
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 321);
  EXPECT_EQ(back.height, 123);
  EXPECT_EQ(back.rgb, img.rgb);
  EXPECT_EQ(test::count_files(dir), 1) << "a temporary file was left behind";
  // Overwriting replaces the file whole.
  write_png(gradient(10, 20), path);
  EXPECT_EQ(png_size(path), std::make_pair(10, 20));
  EXPECT_EQ(test::count_files(dir), 1);
}

TEST(ImageIo, ErrorsNameThePathAndLeaveNothing) {
  const auto dir = test::scratch_dir("png-errors");
  const std::string missing = (dir / "no" / "such" / "folder" / "f.png").string();
  try {
    write_png(gradient(4, 4), missing);
    ADD_FAILURE() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  const std::string bad = (dir / "bad.png").string();
  Image broken = gradient(4, 4);
  broken.rgb.pop_back();
  try {
    write_png(broken, bad);
    ADD_FAILURE() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::count_files(dir), 0);
  EXPECT_THROW(read_png(bad), RenderError);
}

}  // namespace
}  // namespace has
