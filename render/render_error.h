// The one exception type of has_render: every failure to create a GL context, render,
// write an image or encode a video. The message names the problem (and the path, the
// size or the program involved) in words.
#pragma once

#include <stdexcept>

namespace has {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace has
