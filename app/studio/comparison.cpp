#include "app/studio/comparison.h"

namespace has::studio {

void Comparison::start(const Scenario& settings, const mjModel* planner_model,
                       const PlannerOptions& options) {
  for (int i = 0; i < 3; ++i) {
    Scenario one = settings;
    one.actuators = kSets[i];
    ids_[i] = threads_[i].submit(make_plan_request(one, planner_model, options));
  }
  x0_ = settings.x0;
  requested_ = true;
}

void Comparison::clear() { requested_ = false; }

std::shared_ptr<const PublishedPlan> Comparison::plan(int i) const {
  if (!requested_ || i < 0 || i >= 3) return nullptr;
  std::shared_ptr<const PublishedPlan> p = threads_[i].latest();
  // An older answer is for a previous start: not shown.
  // Only the finished search answers (an anytime plan of it is not the comparison's).
  return p && (p->request_id > ids_[i] || (p->request_id == ids_[i] && p->final)) ? p : nullptr;
}

bool Comparison::complete() const {
  if (!requested_) return false;
  for (int i = 0; i < 3; ++i)
    if (!plan(i)) return false;
  return true;
}

}  // namespace has::studio
