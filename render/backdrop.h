// A flat backdrop in place of MuJoCo's skybox, for views drawn by software OpenGL.
//
// mjr_render draws the skybox as a cube-map texture with texture-coordinate generation
// over every background pixel, which llvmpipe pays for per pixel: about 5 ms of the
// studio's 1280x800 frame on a 2-core machine (docs/user-guide.md, "Frame rate"). A
// single box geom that faces the camera just inside the far plane, lit like the rest
// of the scene and coloured so that it shows the skybox's mean colour, fills the same
// pixels for a fraction of that. It is opaque and drawn in mjr_render's opaque pass, so
// transparent geoms blend over it as they did over the skybox.
#pragma once

#include <array>
#include <optional>

#include <mujoco/mujoco.h>

namespace has {

// The mean colour (RGB in [0, 1]) of the model's first skybox texture; nullopt if it
// has none.
std::optional<std::array<float, 3>> skybox_mean_rgb(const mjModel* m);

// The geom colour that the scene's lights turn into `shown` on a surface that faces
// the camera: `shown` divided, per channel, by the ambient plus diffuse lighting of the
// directional lights, which is the same at every pixel of the face (spot lights add
// their own soft patch on top). Clamped to [0, 1].
std::array<float, 4> backdrop_rgba(const mjvScene* scn, const std::array<float, 3>& shown);

// Appends the backdrop to scn (if it has room) for its current camera and a viewport of
// the given aspect ratio (width / height): a box facing the camera at 0.9 of the far
// distance, wide enough to cover the whole view with a margin. Call after
// mjv_updateScene / mjv_updateCamera, with the skybox flag off.
void add_backdrop(mjvScene* scn, double aspect, const std::array<float, 4>& rgba);

}  // namespace has
