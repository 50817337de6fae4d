#include "render/offscreen_context.h"

#include <GL/osmesa.h>

#include <string>

namespace has {

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw RenderError("offscreen context: the size must be positive, got " +
                      std::to_string(width) + "x" + std::to_string(height));
  }
  buffer_.resize(static_cast<std::size_t>(width) * height * 4);
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, /*depthBits=*/24, /*stencilBits=*/8,
                                    /*accumBits=*/0, /*sharelist=*/nullptr);
  if (context_ == nullptr) {
    throw RenderError(
        "offscreen context: OSMesa could not create an RGBA context with 24 depth and 8 "
        "stencil bits (is Mesa's libOSMesa installed and working?)");
  }
  try {
    make_current();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

OffscreenContext::~OffscreenContext() {
  if (OSMesaGetCurrentContext() == context_) {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }
  OSMesaDestroyContext(context_);
}

void OffscreenContext::make_current() {
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw RenderError("offscreen context: OSMesa could not make the " +
                      std::to_string(width_) + "x" + std::to_string(height_) +
                      " context current");
  }
}

}  // namespace has
