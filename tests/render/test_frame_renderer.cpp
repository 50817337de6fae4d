// Frames of the default scene from the camera "side": the link where the camera puts
// it, moving right with theta, the muscles' colour following the pressure.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <numeric>
#include <thread>

#include "model/reference_dynamics.h"
#include "render/frame_renderer.h"
#include "render/image_io.h"
#include "render_test_support.h"

namespace has {
namespace {

using test::Box;
using test::Plant;

struct Blue {
  int count = 0, inside = 0;
  double cx = 0, cy = 0;
};

Blue blue_pixels(const Image& img, const Box& region) {
  Blue b;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (test::blue_dominant(img.at(x, y))) {
        ++b.count;
        b.cx += x;
        b.cy += y;
        if (region.contains(x, y)) ++b.inside;
      }
  if (b.count > 0) b.cx /= b.count, b.cy /= b.count;
  return b;
}

Box link_region(const Plant& p, int w, int h) {
  Box a = test::geom_box(p.m.get(), p.d.get(), "link", w, h);
  const Box f = test::geom_box(p.m.get(), p.d.get(), "foot", w, h);
  a.add(f.x0, f.y0);
  a.add(f.x1, f.y1);
  return a.grown(3);
}

TEST(FrameRenderer, LinkIsBlueBelowTheCentreAndTheCornersAreSky) {
  Plant p;
  p.set(0.0);
  AnkleRenderer r(p.m.get(), 320, 240);
  const Image img = r.render(p.d.get());
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  ASSERT_EQ(img.rgb.size(), 320u * 240u * 3u);

  const Box region = link_region(p, 320, 240);
  // The camera looks along +y from z = 0.15 with the link hanging from z = 0 down to
  // z = -0.71: the region lies below the image centre, around the middle column.
  EXPECT_GT(region.y0, 120.0);
  EXPECT_LT(region.x0, 160.0);
  EXPECT_GT(region.x1, 160.0);

  const Blue b = blue_pixels(img, region);
  EXPECT_GT(b.count, 400) << "too few link-coloured pixels";
  EXPECT_GE(b.inside, 0.98 * b.count) << "link-coloured pixels outside the link's region";
  EXPECT_GT(b.cx, 0.40 * 320);
  EXPECT_LT(b.cx, 0.65 * 320);
  EXPECT_GT(b.cy, 0.55 * 240);
  EXPECT_LT(b.cy, 0.85 * 240);

  for (const int x : {2, 317}) {
    const unsigned char* c = img.at(x, 2);
    EXPECT_FALSE(test::blue_dominant(c));
    EXPECT_GT(c[0], 170) << "corner " << x << " is not sky";
    EXPECT_GT(c[1], 170);
    EXPECT_GT(c[2], 180);
    EXPECT_LT(test::saturation(c), 0.15);
  }
}

TEST(FrameRenderer, PositiveAngleSwingsTheLinkToTheRight) {
  Plant p;
  p.set(0.0);
  AnkleRenderer r(p.m.get(), 320, 240);
  const Image rest = r.render(p.d.get());
  const Box rest_region = link_region(p, 320, 240);
  p.set(0.8);
  const Image turned = r.render(p.d.get());
  const Box turned_region = link_region(p, 320, 240);

  const Blue a = blue_pixels(rest, rest_region), b = blue_pixels(turned, turned_region);
  EXPECT_GT(b.cx, a.cx + 12) << "blue centroid did not move right: " << a.cx << " -> " << b.cx;
  EXPECT_LT(b.cy, a.cy) << "a swinging link also rises";
  EXPECT_GE(b.inside, 0.98 * b.count);
  // Where the foot hung at rest, there is hardly any link colour left.
  p.set(0.0);
  const Box rest_foot = test::geom_box(p.m.get(), p.d.get(), "foot", 320, 240);
  const Blue foot_before = blue_pixels(rest, rest_foot), foot_after = blue_pixels(turned, rest_foot);
  EXPECT_GT(foot_before.inside, 200);
  EXPECT_LT(foot_after.inside, 0.2 * foot_before.inside);
  int changed = 0;
  for (int y = static_cast<int>(rest_region.y0); y < rest_region.y1; ++y)
    for (int x = static_cast<int>(rest_region.x0); x < rest_region.x1; ++x)
      changed += std::abs(rest.at(x, y)[2] - turned.at(x, y)[2]) > 30;
  EXPECT_GT(changed, 300);
}

TEST(FrameRenderer, MusclePressureSaturatesItsColour) {
  Plant p;
  AnkleRenderer r(p.m.get(), 320, 240);
  p.set(0.0, 0.0, 0.0);
  const Image low = r.render(p.d.get());
  p.set(0.0, 1.0, 0.0);
  const Image high = r.render(p.d.get());
  // The middle third of muscle 1's image box (away from its rounded ends).
  const Box box = test::geom_box(p.m.get(), p.d.get(), "muscle1", 320, 240);
  const double cx = 0.5 * (box.x0 + box.x1), h = box.y1 - box.y0;
  double s_low = 0, s_high = 0;
  int n = 0;
  for (int y = static_cast<int>(box.y0 + h / 3); y < box.y1 - h / 3; ++y)
    for (int x = static_cast<int>(cx - 2); x <= cx + 2; ++x, ++n) {
      s_low += test::saturation(low.at(x, y));
      s_high += test::saturation(high.at(x, y));
    }
  ASSERT_GT(n, 20);
  s_low /= n, s_high /= n;
  EXPECT_LT(s_low, 0.35) << "an empty muscle should look pale";
  EXPECT_GT(s_high, 0.75) << "a full muscle should look saturated";
  EXPECT_GT(s_high, s_low + 0.4);
  // Muscle 2 (P2 = 0 in both) looks the same.
  const Box box2 = test::geom_box(p.m.get(), p.d.get(), "muscle2", 320, 240);
  const int x2 = static_cast<int>(0.5 * (box2.x0 + box2.x1)), y2 = static_cast<int>(0.5 * (box2.y0 + box2.y1));
  EXPECT_NEAR(test::saturation(low.at(x2, y2)), test::saturation(high.at(x2, y2)), 0.05);
}

TEST(FrameRenderer, GhostsAddPaleLinksAtTheirAngles) {
  Plant p;
  p.set(0.0);
  AnkleRenderer r(p.m.get(), 320, 240);
  const Image plain = r.render(p.d.get());
  const Image ghosted = r.render(p.d.get(), nullptr, {0.8});
  p.set(0.8);
  const Box ghost_region = link_region(p, 320, 240);
  int changed = 0;
  for (int y = static_cast<int>(ghost_region.y0); y < ghost_region.y1; ++y)
    for (int x = static_cast<int>(ghost_region.x0); x < ghost_region.x1; ++x)
      changed += std::abs(plain.at(x, y)[2] - ghosted.at(x, y)[2]) +
                     std::abs(plain.at(x, y)[0] - ghosted.at(x, y)[0]) > 30;
  EXPECT_GT(changed, 150) << "no ghost where the link would be at theta = 0.8";
}

TEST(FrameRenderer, SizeBeyondTheOffscreenBufferNamesTheLimit) {
  Plant p;
  try {
    AnkleRenderer r(p.m.get(), 2000, 1000);
    FAIL() << "no error for 2000x1000";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("1920x1080"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("offwidth"), std::string::npos) << e.what();
  }
  EXPECT_THROW(AnkleRenderer(p.m.get(), 0, 10), RenderError);
  EXPECT_NO_THROW(AnkleRenderer(p.m.get(), 1920, 1080));
}

TEST(FrameRenderer, RenderFrameKeepsOneRendererPerThread) {
  Plant p;
  p.set(0.3, 0.5, 0.2);
  FrameRequest req;
  req.model = p.m.get();
  req.data = p.d.get();
  req.width = 160;
  req.height = 120;
  const Image a = render_frame(req);
  const Image b = render_frame(req);
  AnkleRenderer r(p.m.get(), 160, 120);
  const Image c = r.render(p.d.get());
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.rgb, c.rgb);
  req.width = 200;
  EXPECT_EQ(render_frame(req).width, 200);
}

TEST(FrameRenderer, TwoRenderersOnOneThreadDoNotDisturbEachOther) {
  Plant p;
  p.set(0.5);
  AnkleRenderer a(p.m.get(), 160, 120);
  const Image first = a.render(p.d.get());
  {
    AnkleRenderer b(p.m.get(), 320, 240);
    b.render(p.d.get());
  }
  EXPECT_EQ(a.render(p.d.get()).rgb, first.rgb);
}

TEST(FrameRenderer, MultisamplingSmoothsEdgesOnly) {
  Plant p;
  p.set(0.3);
  const Image plain = AnkleRenderer(p.m.get(), 320, 240).render(p.d.get());
  RenderOptions options;
  options.multisamples = 4;
  const Image smooth = AnkleRenderer(p.m.get(), 320, 240, options).render(p.d.get());
  ASSERT_EQ(smooth.rgb.size(), plain.rgb.size());
  EXPECT_NE(smooth.rgb, plain.rgb);
  const Box region = link_region(p, 320, 240);
  const Blue a = blue_pixels(plain, region), b = blue_pixels(smooth, region);
  EXPECT_NEAR(a.cx, b.cx, 1.0);
  EXPECT_NEAR(a.cy, b.cy, 1.0);
}

TEST(FrameRenderer, LeavesTextureUnitZeroActive) {
  Plant p;
  p.set(0.1);
  AnkleRenderer r(p.m.get(), 160, 120);
  OverlayInfo info;
  r.render(p.d.get(), &info, {0.3});
  GLint unit = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
  EXPECT_EQ(unit, GL_TEXTURE0);
}

TEST(FrameRenderer, OneRendererPerThreadRunsConcurrently) {
  Plant p;
  p.set(-0.4, 0.7, 0.1, 0.3);
  const Image reference = AnkleRenderer(p.m.get(), 160, 120).render(p.d.get());
  std::vector<Image> results(3);
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t)
    threads.emplace_back([&, t] {
      // Each thread has its own data, renderer and GL context; the model is shared.
      DataPtr d(mj_makeData(p.m.get()));
      mj_copyData(d.get(), p.m.get(), p.d.get());
      AnkleRenderer r(p.m.get(), 160, 120);
      for (int k = 0; k < 5; ++k) results[t] = r.render(d.get());
      results[t] = render_frame({p.m.get(), d.get(), 160, 120, nullptr, {}, {}});
    });
  for (auto& th : threads) th.join();
  for (const Image& img : results) EXPECT_EQ(img.rgb, reference.rgb);
}

// Writes a 640x480 frame with overlays to $HAS_RENDER_SAMPLE_DIR (when set) and
// measures render + read-back time at 640x480.
TEST(FrameRenderer, SampleFrameAndTiming) {
  Plant p;
  p.set(-0.55, 0.62, 0.08, 0.45);
  OverlayInfo info;
  info.time = 1.37;
  info.title = "Case 2 - hybrid - MPC";
  info.cost = 12.345;
  info.target_theta = 0.0;
  const auto t = joint_torques(read_plant_parameters(p.m.get()), read_state(p.m.get(), p.d.get()));
  info.tau_a = t.tau_a;
  info.tau_m = t.tau_m;
  for (int k = 0; k <= 137; ++k) {
    const double s = 0.01 * k;
    info.history_t.push_back(s);
    info.history_tau_a.push_back(t.tau_a * (1 - std::exp(-2 * s)) + 2 * std::sin(4 * s));
    info.history_tau_m.push_back(t.tau_m * std::cos(3 * s));
  }
  const std::vector<double> ghosts = {-0.4, -0.25, -0.12, -0.04, 0.0};
  AnkleRenderer r(p.m.get(), 640, 480);
  Image img = r.render(p.d.get(), &info, ghosts);
  if (const char* dir = std::getenv("HAS_RENDER_SAMPLE_DIR")) {
    std::filesystem::create_directories(dir);
    write_png(img, std::string(dir) + "/frame.png");
    p.set(0.35, 0.05, 0.3, -0.3);  // string 1 slack
    write_png(r.render(p.d.get(), &info), std::string(dir) + "/slack.png");
    p.set(-0.55, 0.62, 0.08, 0.45);
  }
  const int n = 30;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) img = r.render(p.d.get(), &info, ghosts);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / n;
  RecordProperty("ms_per_640x480_frame", std::to_string(ms));
  std::printf("640x480 frame with overlays and ghosts: %.2f ms (render + read-back)\n", ms);
  EXPECT_LT(ms, 1000.0);
}

}  // namespace
}  // namespace has
