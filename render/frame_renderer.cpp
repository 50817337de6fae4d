#include "render/frame_renderer.h"

#include "model/ankle_model.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <string>

namespace has {
namespace {

// mjr_makeContext loads MuJoCo's OpenGL function pointers (process-wide) on first use;
// make and free contexts one at a time so that renderers on several threads can start
// together.
std::mutex& context_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// Text stays readable from thumbnails to full HD.
int font_scale_for(int height) {
  if (height < 400) return mjFONTSCALE_100;
  if (height < 800) return mjFONTSCALE_150;
  if (height < 1000) return mjFONTSCALE_200;
  return mjFONTSCALE_250;
}

const mjModel* checked(const mjModel* m, int width, int height) {
  if (m == nullptr) throw RenderError("renderer: no model");
  if (width <= 0 || height <= 0)
    throw RenderError("renderer: the image size must be positive, got " + size_text(width, height));
  const int max_w = m->vis.global.offwidth, max_h = m->vis.global.offheight;
  if (width > max_w || height > max_h)
    throw RenderError("renderer: " + size_text(width, height) +
                      " exceeds the offscreen buffer limit of " + size_text(max_w, max_h) +
                      " (the MJCF's <visual><global offwidth offheight>)");
  return m;
}

}  // namespace

AnkleRenderer::AnkleRenderer(const mjModel* m, int width, int height, RenderOptions options)
    : m_(checked(m, width, height)),
      width_(width),
      height_(height),
      options_(options),
      context_(width, height),
      scene_(m),
      overlay_(options.overlay) {
  // MuJoCo sizes its offscreen framebuffer from the model's <global offwidth
  // offheight>; software rendering pays for every pixel cleared and resolved, so make
  // the context from a copy whose buffer is exactly the image size.
  ModelPtr sized(mj_copyModel(nullptr, m));
  if (!sized) throw RenderError("renderer: could not copy the model");
  sized->vis.global.offwidth = width;
  sized->vis.global.offheight = height;
  sized->vis.quality.offsamples = std::max(0, options.multisamples);
  bool shadows = false;
  for (int i = 0; i < m->nlight; ++i) shadows = shadows || m->light_castshadow[i];
  if (!shadows) sized->vis.quality.shadowsize = 0;  // no shadow map to allocate
  std::lock_guard lock(context_mutex());
  mjr_defaultContext(&con_);
  mjr_makeContext(sized.get(), &con_, font_scale_for(height));
  if (con_.offFBO == 0 || con_.offWidth < width || con_.offHeight < height) {
    mjr_freeContext(&con_);
    throw RenderError("renderer: MuJoCo could not allocate a " + size_text(width, height) +
                      " offscreen framebuffer (got " + size_text(con_.offWidth, con_.offHeight) +
                      ")");
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  readback_.resize(static_cast<std::size_t>(width) * height * 3);
}

AnkleRenderer::~AnkleRenderer() {
  try {
    context_.make_current();
    std::lock_guard lock(context_mutex());
    mjr_freeContext(&con_);
  } catch (...) {
    // The context is destroyed next anyway, and its GL objects with it.
  }
}

Image AnkleRenderer::render(const mjData* d, const OverlayInfo* overlay,
                            const std::vector<double>& ghost_thetas) {
  if (d == nullptr) throw RenderError("renderer: no mjData");
  context_.make_current();
  scene_.update(d, ghost_thetas,
                overlay ? std::optional<double>(overlay->target_theta) : std::nullopt);

  const mjrRect viewport{0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  mjr_render(viewport, scene_.scene(), &con_);
  if (overlay) {
    OverlayScene facts;
    facts.theta = scene_.theta();
    facts.ghosts = !ghost_thetas.empty();
    overlay_.draw(*overlay, facts, viewport, con_);
  }
  mjr_readPixels(readback_.data(), nullptr, viewport, &con_);

  // mjr_render may leave a texture unit other than GL_TEXTURE0 active (it uses further
  // units for shadow maps, the skybox and reflections); code that shares this context
  // afterwards (ImGui's renderer in the studio) assumes unit 0, so restore it here. (With
  // assets/ankle.xml and MuJoCo 2.2.2 unit 0 was measured active anyway; do not rely on
  // it: other models and versions differ.)
  glActiveTexture(GL_TEXTURE0);

  // OpenGL rows run bottom-up; Image rows run top-down.
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgb.resize(readback_.size());
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y)
    std::memcpy(img.rgb.data() + static_cast<std::size_t>(y) * row,
                readback_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
  return img;
}

Image render_frame(const FrameRequest& request) {
  thread_local std::unique_ptr<AnkleRenderer> renderer;
  if (!renderer || renderer->model() != request.model || renderer->width() != request.width ||
      renderer->height() != request.height ||
      renderer->options().multisamples != request.options.multisamples ||
      renderer->options().overlay.torque_full_scale != request.options.overlay.torque_full_scale ||
      renderer->options().overlay.history_window != request.options.overlay.history_window) {
    renderer.reset();  // free the old context before making the new one
    renderer = std::make_unique<AnkleRenderer>(request.model, request.width, request.height,
                                               request.options);
  }
  return renderer->render(request.data, request.overlay, request.ghost_thetas);
}

}  // namespace has
