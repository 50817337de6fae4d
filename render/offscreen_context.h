// A headless OpenGL context: OSMesa (Mesa's software rasteriser) rendering into a
// buffer in main memory, so MuJoCo can draw with DISPLAY unset and no GPU.
//
// MuJoCo renders into its own offscreen framebuffer object (mjFB_OFFSCREEN, sized by
// the MJCF's <global offwidth offheight>); the OSMesa buffer only has to exist for the
// context to be current. A context is current on one thread at a time: use one
// OffscreenContext per thread and call make_current() before GL work (AnkleRenderer
// does this on every frame).
#pragma once

#include <vector>

#include "render/render_error.h"

struct osmesa_context;  // OSMesaContext, from <GL/osmesa.h>

namespace has {

class OffscreenContext {
 public:
  // Creates an RGBA context with 24 depth and 8 stencil bits and makes it current.
  // Throws RenderError when the size is not positive or OSMesa cannot create or bind
  // the context.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Binds this context (and its buffer) to the calling thread. Throws RenderError.
  void make_current();

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_;
  int height_;
  osmesa_context* context_ = nullptr;
  std::vector<unsigned char> buffer_;  // width * height RGBA bytes
};

}  // namespace has
