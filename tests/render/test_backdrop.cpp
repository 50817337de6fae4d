// The backdrop that replaces the skybox in the studio's view (render/backdrop.h): the
// skybox's mean colour, and a box that shows exactly that colour on every background
// pixel of a real mjr_render, whichever way the free camera looks.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include <mujoco/mujoco.h>

#include "model/ankle_model.h"
#include "render/backdrop.h"
#include "render/offscreen_context.h"

namespace has {
namespace {

// A 2D texture before the skybox, so the skybox is not texture 0.
constexpr const char* kTwoTextures = R"(<mujoco><asset>
  <texture name="plain" type="2d" builtin="flat" rgb1="0.9 0.1 0.1" width="8" height="8"/>
  <texture name="sky" type="skybox" builtin="gradient" rgb1="1 1 1" rgb2="0 0 0" width="16" height="16"/>
</asset><worldbody><geom type="sphere" size="0.1"/></worldbody></mujoco>)";

ModelPtr model_from(const char* xml) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "m.xml", static_cast<int>(std::strlen(xml)));
  std::memcpy(vfs.filedata[0], xml, std::strlen(xml));
  char error[500] = "";
  ModelPtr m(mj_loadXML("m.xml", &vfs, error, sizeof(error)));
  mj_deleteVFS(&vfs);
  EXPECT_TRUE(m) << error;
  return m;
}

TEST(Backdrop, IsTheMeanOfTheSkyboxTextureAndOfNoOther) {
  ModelPtr m = model_from(kTwoTextures);
  ASSERT_TRUE(m);
  ASSERT_EQ(m->ntex, 2);
  ASSERT_EQ(m->tex_type[1], mjTEXTURE_SKYBOX);
  // Repaint the skybox: a quarter of its texels (60, 120, 200), the rest (20, 40, 250).
  const long texels = static_cast<long>(m->tex_width[1]) * m->tex_height[1];
  mjtByte* rgb = m->tex_rgb + m->tex_adr[1];
  for (long i = 0; i < texels; ++i) {
    const bool first = i < texels / 4;
    rgb[3 * i] = first ? 60 : 20;
    rgb[3 * i + 1] = first ? 120 : 40;
    rgb[3 * i + 2] = first ? 200 : 250;
  }
  const auto mean = skybox_mean_rgb(m.get());
  ASSERT_TRUE(mean);
  const double expected[3] = {(60 + 3 * 20) / 4.0 / 255, (120 + 3 * 40) / 4.0 / 255, (200 + 3 * 250) / 4.0 / 255};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR((*mean)[c], expected[c], 1e-6) << "channel " << c;

  ModelPtr plain = model_from(R"(<mujoco><worldbody><geom type="sphere" size="0.1"/></worldbody></mujoco>)");
  ASSERT_TRUE(plain);
  EXPECT_FALSE(skybox_mean_rgb(plain.get())) << "a model without a skybox has no backdrop";
}

// Renders the ankle's scene with only the backdrop in it and returns the viewport's
// pixels (RGB).
std::vector<unsigned char> render_backdrop_only(const mjModel* m, mjData* d, mjrContext* con,
                                                mjvScene* scn, double azimuth, double elevation,
                                                const std::array<float, 3>& shown, int w, int h) {
  mjvOption opt;
  mjv_defaultOption(&opt);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  cam.azimuth = azimuth;
  cam.elevation = elevation;
  cam.distance = 4.0;
  mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, scn);
  scn->ngeom = 0;  // the ankle's geoms out: every pixel is background
  scn->flags[mjRND_SKYBOX] = 0;
  add_backdrop(scn, static_cast<double>(w) / h, backdrop_rgba(scn, shown));
  const mjrRect viewport{0, 0, w, h};
  mjr_setBuffer(mjFB_OFFSCREEN, con);
  mjr_render(viewport, scn, con);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * h * 3);
  mjr_readPixels(rgb.data(), nullptr, viewport, con);
  return rgb;
}

TEST(Backdrop, ShowsTheSkysMeanColourOnEveryPixelFromEveryDirection) {
  constexpr int kW = 320, kH = 180;  // wider than tall, as the studio's view
  OffscreenContext gl(kW, kH);
  ModelPtr m = load_ankle_model(default_model_path());
  m->vis.global.offwidth = kW;
  m->vis.global.offheight = kH;
  // A headlight with distinct channels, so a channel mix-up or a missing diffuse term
  // shows, and the MJCF's key light made directional, lit from the front in some views
  // and from behind in others.
  m->vis.headlight.ambient[0] = 0.20f, m->vis.headlight.ambient[1] = 0.30f, m->vis.headlight.ambient[2] = 0.10f;
  m->vis.headlight.diffuse[0] = 0.50f, m->vis.headlight.diffuse[1] = 0.45f, m->vis.headlight.diffuse[2] = 0.70f;
  ASSERT_EQ(m->nlight, 1);
  m->light_directional[0] = 1;
  const float key_ambient[3] = {0.05f, 0.04f, 0.03f}, key_diffuse[3] = {0.30f, 0.20f, 0.25f};
  for (int c = 0; c < 3; ++c) m->light_ambient[c] = key_ambient[c], m->light_diffuse[c] = key_diffuse[c];
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(m.get(), &scn, 100);
  mjrContext con;
  mjr_defaultContext(&con);
  mjr_makeContext(m.get(), &con, mjFONTSCALE_100);
  const std::array<float, 3> shown = {0.62f, 0.55f, 0.71f};  // reachable: below every channel's lighting
  // From the side, from above, from behind and below: the box must face the camera,
  // lie inside the far plane and cover the view each time.
  for (const auto& [azimuth, elevation] : {std::pair{90.0, -5.0}, {30.0, -70.0}, {250.0, 40.0}}) {
    const auto rgb = render_backdrop_only(m.get(), d.get(), &con, &scn, azimuth, elevation, shown, kW, kH);
    int off = 0;
    for (std::size_t p = 0; p < rgb.size() / 3; ++p)
      for (int c = 0; c < 3; ++c)
        if (std::abs(rgb[3 * p + c] - 255.0 * shown[c]) > 2.5) ++off;  // 8-bit rounding and GL's float lighting
    EXPECT_EQ(off, 0) << "pixel channels off the sky's colour from azimuth " << azimuth << ", elevation "
                      << elevation << " (first pixel " << int(rgb[0]) << " " << int(rgb[1]) << " " << int(rgb[2]) << ")";
  }
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
}

}  // namespace
}  // namespace has
