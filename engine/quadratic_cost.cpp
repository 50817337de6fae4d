#include "engine/quadratic_cost.h"

namespace has {

double QuadraticCost::total(const std::vector<State>& states,
                            const std::vector<Control>& controls) const {
  double v = terminal(states.back());
  for (const Control& u : controls) v += running(u);
  return v;
}

}  // namespace has
