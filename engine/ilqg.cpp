#include "engine/ilqg.h"

namespace has::engine {

std::string_view to_string(IlqgTermination reason) {
  switch (reason) {
    case IlqgTermination::kCostConverged: return "cost converged";
    case IlqgTermination::kGradientConverged: return "gradient converged";
    case IlqgTermination::kNoDescent: return "no descent direction (local minimum)";
    case IlqgTermination::kMaxIterations: return "iteration limit";
    case IlqgTermination::kCancelled: return "cancelled";
    case IlqgTermination::kNonFiniteStart: return "initial rollout not finite";
    case IlqgTermination::kTimeBudget: return "time budget reached";
  }
  return "unknown";
}

bool is_converged(IlqgTermination reason) {
  return reason == IlqgTermination::kCostConverged ||
         reason == IlqgTermination::kGradientConverged || reason == IlqgTermination::kNoDescent;
}

}  // namespace has::engine
