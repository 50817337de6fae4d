#include <gtest/gtest.h>

#include <cmath>

#include "analysis/tracking_error.h"
#include "analysis_test_support.h"

namespace has::analysis {
namespace {

using testing::expect_refused;
using testing::sines;

// theta = reference + 0.25 (-1)^k: every error is 0.25 in size, so the RMS is 0.25
// whatever the reference; and an error of 0.7 on half the samples gives 0.7 / sqrt(2).
TEST(RmsTrackingError, IsTheRootMeanSquareOfTheDifference) {
  const std::vector<double> reference = sines(101, 0.2, {{0.9, 3.4}});
  std::vector<double> alternating = reference, half = reference;
  for (std::size_t k = 0; k < reference.size(); ++k) alternating[k] += k % 2 ? -0.25 : 0.25;
  std::vector<double> r100(reference.begin(), reference.begin() + 100);
  std::vector<double> h100 = r100;
  for (std::size_t k = 0; k < 50; ++k) h100[k] -= 0.7;
  EXPECT_NEAR(rms_tracking_error(alternating, reference), 0.25, 1e-15);
  EXPECT_NEAR(rms_tracking_error(h100, r100), 0.7 / std::sqrt(2.0), 1e-15);
  EXPECT_EQ(rms_tracking_error(reference, reference), 0.0);
}

TEST(RmsTrackingError, RefusesBadInputNamingIt) {
  expect_refused([] { rms_tracking_error({}, {}); }, "theta: needs at least 1 samples, got 0");
  expect_refused([] { rms_tracking_error({1.0, 2.0}, {1.0}); },
                 "theta and reference: lengths differ (2 and 1)");
  expect_refused([] { rms_tracking_error({1.0, 2.0}, {1.0, INFINITY}); },
                 "reference: sample 1 is not finite");
}

}  // namespace
}  // namespace has::analysis
