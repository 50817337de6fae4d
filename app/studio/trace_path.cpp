#include "app/studio/trace_path.h"

#include <cmath>

namespace has::studio {

std::vector<double> arc_trace_angles(const std::vector<double>& thetas, double chord_rad,
                                     double turn_rad) {
  std::vector<double> out;
  if (thetas.empty()) return out;
  out.push_back(thetas.front());
  double extreme = thetas.front();  // the farthest angle of the current leg
  int direction = 0;                // of the current leg: +1, -1, or 0 before it moves
  for (const double theta : thetas) {
    if (direction == 0) {
      if (std::abs(theta - out.back()) > turn_rad) {
        direction = theta > out.back() ? 1 : -1;
        extreme = theta;
      }
    } else if ((theta - extreme) * direction >= 0.0) {
      extreme = theta;
    } else if ((extreme - theta) * direction > turn_rad) {  // a turn: the leg ends
      if (extreme != out.back()) out.push_back(extreme);
      direction = -direction;
      extreme = theta;
    }
    // A long leg gets a vertex every chord_rad (the farthest point so far may only
    // have passed it; the chord then is a little longer, by at most one step's travel).
    if (direction != 0 && std::abs(extreme - out.back()) >= chord_rad) out.push_back(extreme);
  }
  if (direction != 0 && extreme != out.back()) out.push_back(extreme);
  return out;
}

}  // namespace has::studio
