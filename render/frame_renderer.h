// Pixels of the ankle: a persistent renderer that owns its OSMesa context, MuJoCo's
// scene and GPU-side context (mjrContext), and the overlay painter, and turns a state
// (mjData) into an RGB image, optionally with overlays and ghosts of the plan.
//
// One AnkleRenderer per thread (its GL context is bound to the thread that renders);
// it is neither copyable nor movable. render_frame() is the one-call form that keeps
// such a renderer per thread.
#pragma once

#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/ankle_scene.h"
#include "render/image.h"
#include "render/offscreen_context.h"
#include "render/overlay.h"
#include "render/render_error.h"

namespace has {

struct RenderOptions {
  // Multisample antialiasing of the offscreen buffer (the MJCF's offsamples is not
  // used). In software (llvmpipe) 4x costs about three times the frame time of 0:
  // measured at 640x480 with overlays, ~15 ms of CPU per frame at 0 and ~45 ms at 4,
  // so 0 keeps the renderer faster than real time at 30 fps; use 4 for offline video.
  int multisamples = 0;
  OverlayStyle overlay;
};

class AnkleRenderer {
 public:
  // The model must outlive the renderer. The size must be positive and fit the MJCF's
  // offscreen buffer (<visual><global offwidth offheight>, 1920x1080 in
  // assets/ankle.xml); otherwise RenderError, naming the limit.
  AnkleRenderer(const mjModel* m, int width, int height, RenderOptions options = {});
  ~AnkleRenderer();
  AnkleRenderer(const AnkleRenderer&) = delete;
  AnkleRenderer& operator=(const AnkleRenderer&) = delete;

  // Draws the state in d (qpos, qvel, act: see AnkleScene::update) from the camera
  // "side"; with `overlay`, also the 2D overlays, and the target marker turned to
  // overlay->target_theta; ghost_thetas are future angles drawn as transparent links.
  Image render(const mjData* d, const OverlayInfo* overlay = nullptr,
               const std::vector<double>& ghost_thetas = {});

  // Plant parameters changed in the model (write_plant_parameters): re-read them.
  void refresh_parameters() { scene_.refresh_parameters(); }

  int width() const { return width_; }
  int height() const { return height_; }
  const mjModel* model() const { return m_; }
  const RenderOptions& options() const { return options_; }

 private:
  const mjModel* m_;
  int width_, height_;
  RenderOptions options_;
  OffscreenContext context_;  // first: created before and destroyed after the GL users
  AnkleScene scene_;
  mjrContext con_;
  OverlayPainter overlay_;
  std::vector<unsigned char> readback_;  // bottom-up rows from OpenGL
};

struct FrameRequest {
  const mjModel* model = nullptr;
  const mjData* data = nullptr;
  int width = 640;
  int height = 480;
  const OverlayInfo* overlay = nullptr;  // nullptr: no overlays
  std::vector<double> ghost_thetas;
  RenderOptions options;
};

// Renders with this thread's renderer, made on first use and remade when the model
// pointer, the size or the options change (a different model at the same address is
// not noticed: use an AnkleRenderer of your own then). Throws RenderError.
Image render_frame(const FrameRequest& request);

}  // namespace has
