#include "render/backdrop.h"

#include <algorithm>
#include <cmath>

namespace has {
namespace {

constexpr double kDepthFraction = 0.9;  // of the far distance: inside the view volume
constexpr double kMargin = 1.1;         // beyond the frustum's edges at that depth

}  // namespace

std::optional<std::array<float, 3>> skybox_mean_rgb(const mjModel* m) {
  for (int t = 0; t < m->ntex; ++t) {
    if (m->tex_type[t] != mjTEXTURE_SKYBOX) continue;
    const long texels = static_cast<long>(m->tex_width[t]) * m->tex_height[t];
    if (texels <= 0) return std::nullopt;
    const mjtByte* rgb = m->tex_rgb + m->tex_adr[t];
    double sum[3] = {0.0, 0.0, 0.0};
    for (long i = 0; i < texels; ++i)
      for (int c = 0; c < 3; ++c) sum[c] += rgb[3 * i + c];
    std::array<float, 3> mean{};
    for (int c = 0; c < 3; ++c) mean[c] = static_cast<float>(sum[c] / (255.0 * texels));
    return mean;
  }
  return std::nullopt;
}

std::array<float, 4> backdrop_rgba(const mjvScene* scn, const std::array<float, 3>& shown) {
  const mjvGLCamera cam = mjv_averageCamera(scn->camera, scn->camera + 1);
  std::array<double, 3> lighting = {0.0, 0.0, 0.0};
  for (int l = 0; l < scn->nlight; ++l) {
    const mjvLight& light = scn->lights[l];
    // OpenGL scales a spot light's ambient by its cone too: it varies over the face.
    if (!light.directional) continue;
    // The face's normal is -forward. The headlight shines along the view (mjr_render
    // places it in eye coordinates; its dir in the scene is not filled in); any other
    // light falls along its dir.
    double facing = light.headlight ? 1.0 : 0.0;
    if (!light.headlight)
      for (int k = 0; k < 3; ++k) facing += cam.forward[k] * light.dir[k];
    for (int c = 0; c < 3; ++c) lighting[c] += light.ambient[c] + light.diffuse[c] * std::max(facing, 0.0);
  }
  std::array<float, 4> rgba = {0.0f, 0.0f, 0.0f, 1.0f};
  for (int c = 0; c < 3; ++c)
    rgba[c] = lighting[c] > 0.0 ? static_cast<float>(std::clamp(shown[c] / lighting[c], 0.0, 1.0)) : 1.0f;
  return rgba;
}

void add_backdrop(mjvScene* scn, double aspect, const std::array<float, 4>& rgba) {
  if (scn->ngeom >= scn->maxgeom) return;
  const mjvGLCamera cam = mjv_averageCamera(scn->camera, scn->camera + 1);
  const double depth = kDepthFraction * cam.frustum_far;
  // The frustum's half extents at `depth` (frustum_* are given at the near plane).
  const double scale = depth / cam.frustum_near;
  const double half_height = kMargin * scale * std::max(std::abs(cam.frustum_top), std::abs(cam.frustum_bottom));
  const double half_width = kMargin * scale * (std::abs(cam.frustum_center) +
                                               0.5 * aspect * (cam.frustum_top - cam.frustum_bottom));
  mjtNum right[3], up[3], back[3], pos[3];
  for (int k = 0; k < 3; ++k) {
    up[k] = cam.up[k];
    back[k] = -cam.forward[k];
    pos[k] = cam.pos[k] + depth * cam.forward[k];
  }
  mju_cross(right, up, back);  // (right, up, back) is right-handed: the box's +z face looks at the camera
  // mjvGeom's frame: the columns of the row-major matrix are the box's axes.
  const mjtNum mat[9] = {right[0], up[0], back[0], right[1], up[1], back[1], right[2], up[2], back[2]};
  const mjtNum size[3] = {half_width, half_height, 0.01 * depth};
  mjvGeom* g = scn->geoms + scn->ngeom++;
  mjv_initGeom(g, mjGEOM_BOX, size, pos, mat, rgba.data());
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->category = mjCAT_DECOR;
  g->segid = scn->ngeom - 1;
  g->specular = 0.0f;
  g->shininess = 0.0f;
  g->emission = 0.0f;
}

}  // namespace has
