#include "model/string_margins.h"

#include "model/muscle.h"

namespace has {

std::array<double, 2> string_margins(const PlantParameters& p, const State& x) {
  const double length = p.r * x[kTheta];  // muscle 1's side
  return {string_margin(p, x[kP1], length), string_margin(p, x[kP2], -length)};
}

}  // namespace has
