// app/tracking_figure.h: the angle, torque and spectrum panels of a plan's figure.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/series_check.h"
#include "app/tracking_figure.h"
#include "test_support.h"

namespace has {
namespace {

// A tracking-like record: theta follows a 3 Hz sine with a small error, the muscles
// carry a mean and the slow sine, the motor a fast 12 Hz one (bins 3 and 12 of 200
// samples at 5 ms, bin-centred, so the spectra are known exactly).
TrackingSeries synthetic_series() {
  TrackingSeries s;
  s.dt = 0.005;
  for (int k = 0; k < 200; ++k) {
    const double t = k * s.dt, w = 2.0 * std::numbers::pi;
    s.reference.push_back(0.6 * std::sin(w * 3.0 * t));
    s.theta.push_back(s.reference.back() + 0.02 * std::cos(w * 3.0 * t));
    s.torques.tau_a.push_back(1.3 + 2.1 * std::sin(w * 3.0 * t));
    s.torques.tau_m.push_back(0.8 * std::sin(w * 12.0 * t));
  }
  return s;
}

PlanSpectra spectra_of(const TrackingSeries& s) {
  PlanSpectra p;
  p.spectra = analysis::torque_spectra(s.torques.tau_a, s.torques.tau_m, s.dt);
  p.crossover = analysis::torque_crossover(p.spectra);
  return p;
}

// The spectrum panel draws log10 of frequency and power for bins 1 .. N/2, floors the
// round-off bins at 1e-12 of the largest power (a log axis has no zero), and marks the
// crossover with a vertical line at log10 f_c. Catches a linear axis, bin 0 drawn at
// log10 0, a floor that hides real power, the crossover at the wrong place.
TEST(TrackingFigure, DrawsTheSpectraOnLogAxesWithTheCrossover) {
  const TrackingSeries s = synthetic_series();
  const PlanSpectra p = spectra_of(s);
  ASSERT_TRUE(p.crossover.frequency_hz.has_value());
  // The muscles' slow sine ends at bin 4 (Hann's upper neighbour): from bin 5 the motor leads.
  EXPECT_DOUBLE_EQ(*p.crossover.frequency_hz, 5.0);
  const plot::Figure fig = tracking_figure(s, p, "synthetic");
  ASSERT_EQ(fig.panels.size(), 3u);
  const plot::Panel& spectrum = fig.panels[2];
  ASSERT_EQ(spectrum.series.size(), 3u);
  const plot::Series& a = spectrum.series[0];
  ASSERT_EQ(a.x.size(), 100u) << "bins 1 .. 100 of 200 samples";
  EXPECT_DOUBLE_EQ(a.x[0], std::log10(1.0));  // bin 1 = 1 / (200 * 5 ms) = 1 Hz
  EXPECT_DOUBLE_EQ(a.x[2], std::log10(3.0));
  EXPECT_NEAR(a.y[2], std::log10(2.1 * 2.1 / 3.0), 1e-12) << "A^2/3 in the sine's bin";
  const double largest = 2.1 * 2.1 / 3.0;
  EXPECT_NEAR(a.y[50], std::log10(1e-12 * largest), 1e-12) << "round-off drawn at the floor";
  const plot::Series& crossover = spectrum.series[2];
  EXPECT_EQ(crossover.x, (std::vector<double>{std::log10(5.0), std::log10(5.0)}));
  // The torques over time, at t = k dt.
  EXPECT_DOUBLE_EQ(fig.panels[1].series[1].x[7], 7 * 0.005);
  EXPECT_EQ(fig.panels[1].series[1].y, s.torques.tau_m);
  EXPECT_EQ(fig.panels[0].series[0].y, s.reference);
}

TEST(TrackingFigure, WritesAPngAndRefusesSeriesThatDoNotMatch) {
  test::TempFolder tmp;
  const TrackingSeries s = synthetic_series();
  const std::string path = tmp / "tracking.png";
  write_tracking_figure(path, s, spectra_of(s), "synthetic");
  const std::string png = test::read_text(path);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  TrackingSeries shorter = s;
  shorter.reference.pop_back();
  EXPECT_THROW(write_tracking_figure(tmp / "bad.png", shorter, spectra_of(s), "bad"),
               analysis::AnalysisError);
  EXPECT_FALSE(std::filesystem::exists(tmp / "bad.png"));
}

}  // namespace
}  // namespace has
