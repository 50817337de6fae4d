// The two strings' margins at a state of the ankle: eq. (2)'s L0 keps P_k - length_k,
// with length_1 = +r theta and length_2 = -r theta (the pulley side each string wraps).
// The one place that knows which sign goes with which muscle, for every caller that
// starts from a State (the certificate's mode constraints, its schedules, the tests).
#pragma once

#include <array>

#include "model/plant_parameters.h"
#include "model/plant_types.h"

namespace has {

// margin[0] for muscle 1 (pressure P1), margin[1] for muscle 2 (P2); >= 0 is taut.
std::array<double, 2> string_margins(const PlantParameters& p, const State& x);

}  // namespace has
