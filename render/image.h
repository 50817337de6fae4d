// An 8-bit RGB picture in memory, rows top first (the order PNG and ffmpeg's rawvideo
// expect; OpenGL's bottom-up rows are flipped when a frame is read back).
#pragma once

#include <cstddef>
#include <vector>

namespace has {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  // width * height * 3 bytes, row-major, top row first

  // Pointer to the pixel (x, y), x to the right, y downwards from the top-left corner.
  const unsigned char* at(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
  unsigned char* at(int x, int y) {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

}  // namespace has
