#include "app/studio/trace_path.h"

#include <algorithm>
#include <cmath>

namespace has::studio {

std::vector<double> arc_trace_angles(const std::vector<double>& thetas, double chord_rad,
                                     double rest_rad) {
  if (thetas.empty()) return {};
  const auto [lo, hi] = std::minmax_element(thetas.begin(), thetas.end());
  const double span = *hi - *lo;
  if (span <= rest_rad) return {thetas.front()};
  const int chords = static_cast<int>(std::ceil(span / chord_rad));
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(chords) + 1);
  for (int k = 0; k < chords; ++k) out.push_back(*lo + span * k / chords);
  out.push_back(*hi);
  return out;
}

}  // namespace has::studio
