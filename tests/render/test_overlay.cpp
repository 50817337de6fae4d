// The 2D overlays: drawn only when asked, torque bars signed and to one scale, and
// sizes from thumbnails to full HD.
#include <gtest/gtest.h>

#include <cstdlib>

#include "render/frame_renderer.h"
#include "render_test_support.h"

namespace has {
namespace {

using test::Plant;

// Pixels that differ between two frames and have the given colour in the second.
struct Diff {
  int count = 0;
  double cx = 0;
};
Diff coloured_diff(const Image& base, const Image& img, const unsigned char rgb[3]) {
  Diff d;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* a = base.at(x, y);
      const unsigned char* b = img.at(x, y);
      if (a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) continue;
      if (std::abs(b[0] - rgb[0]) <= 3 && std::abs(b[1] - rgb[1]) <= 3 && std::abs(b[2] - rgb[2]) <= 3) {
        ++d.count;
        d.cx += x;
      }
    }
  if (d.count) d.cx /= d.count;
  return d;
}

// The bar colours of overlay.cpp (muscles 0.98 0.50 0.15, motor 0.20 0.88 0.38).
const unsigned char kOrange[3] = {250, 128, 38};
const unsigned char kGreen[3] = {51, 224, 97};

class Overlay : public ::testing::Test {
 protected:
  Plant p;
  AnkleRenderer r{p.m.get(), 640, 480};
  OverlayInfo info;
  void SetUp() override {
    p.set(0.2, 0.3, 0.3, 0.1);
    info.title = "Case 1 - hybrid - plan";
    info.time = 0.5;
    info.cost = 3.25;
  }
  Image with(double tau_a, double tau_m) {
    OverlayInfo i = info;
    i.tau_a = tau_a;
    i.tau_m = tau_m;
    return r.render(p.d.get(), &i);
  }
};

TEST_F(Overlay, DrawnOnlyWhenAsked) {
  const Image plain = r.render(p.d.get());
  const Image over = r.render(p.d.get(), &info);
  EXPECT_EQ(plain.rgb, r.render(p.d.get()).rgb) << "rendering is not repeatable";
  // The caption band darkens the top rows; the bottom corners hold the panels.
  auto mean = [](const Image& img, int x0, int y0, int x1, int y1) {
    double s = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) s += img.at(x, y)[0] + img.at(x, y)[1] + img.at(x, y)[2];
    return s / ((x1 - x0) * (y1 - y0) * 3);
  };
  EXPECT_LT(mean(over, 300, 2, 340, 10), 0.7 * mean(plain, 300, 2, 340, 10));
  EXPECT_LT(mean(over, 10, 440, 60, 470), 0.7 * mean(plain, 10, 440, 60, 470));
  EXPECT_LT(mean(over, 580, 440, 630, 470), 0.7 * mean(plain, 580, 440, 630, 470));
}

TEST_F(Overlay, TorqueBarsAreSignedAndToOneScale) {
  const Image zero = with(0.0, 0.0);
  const Diff a_pos = coloured_diff(zero, with(8.0, 0.0), kOrange);
  const Diff a_neg = coloured_diff(zero, with(-8.0, 0.0), kOrange);
  const Diff m_pos = coloured_diff(zero, with(0.0, 2.0), kGreen);
  const Diff a_full = coloured_diff(zero, with(16.0, 0.0), kOrange);
  const Diff a_over = coloured_diff(zero, with(40.0, 0.0), kOrange);
  ASSERT_GT(a_pos.count, 100);
  ASSERT_GT(m_pos.count, 20);
  // Same bar height: areas are lengths. 8 N m against 2 N m: four times the bar.
  EXPECT_NEAR(static_cast<double>(a_pos.count) / m_pos.count, 4.0, 0.5);
  EXPECT_NEAR(static_cast<double>(a_full.count) / a_pos.count, 2.0, 0.15);
  EXPECT_EQ(a_over.count, a_full.count) << "beyond full scale the bar is clipped";
  EXPECT_NEAR(a_neg.count, a_pos.count, 0.05 * a_pos.count);
  EXPECT_LT(a_neg.cx + 20, a_pos.cx) << "negative torque must extend to the left";
}

TEST(OverlaySizes, ThumbnailAndFullHdRender) {
  Plant p;
  p.set(-0.3, 0.4, 0.1, 0.2);
  OverlayInfo info;
  info.title = "Case 2 - pneumatic - MPC, a long title that will not fit in a small frame";
  for (int k = 0; k < 3000; ++k) {  // more points than a figure line holds
    info.history_t.push_back(0.001 * k);
    info.history_tau_a.push_back(std::sin(0.001 * k));
    info.history_tau_m.push_back(0.1);
  }
  info.time = 3.0;
  for (auto [w, h] : {std::pair{320, 240}, std::pair{1920, 1080}}) {
    AnkleRenderer r(p.m.get(), w, h);
    const Image img = r.render(p.d.get(), &info, {0.0});
    EXPECT_EQ(img.width, w);
    EXPECT_EQ(img.height, h);
  }
}

}  // namespace
}  // namespace has
