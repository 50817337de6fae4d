// One optimal control problem as the engine solves it: from x0, `horizon` steps of a
// plant, minimising `cost` with every control in [lower, upper] (lower == upper pins a
// control). The cost is referenced, not owned: it must outlive the solve.
#pragma once

#include "engine/cost.h"

namespace has::engine {

template <int NX, int NU>
struct Problem {
  typename Dims<NX, NU>::State x0 = Dims<NX, NU>::State::Zero();
  int horizon = 0;
  const Cost<NX, NU>* cost = nullptr;
  typename Dims<NX, NU>::Control lower = Dims<NX, NU>::Control::Zero();
  typename Dims<NX, NU>::Control upper = Dims<NX, NU>::Control::Zero();
};

}  // namespace has::engine
