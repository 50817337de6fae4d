// The fixed-schedule solves that one plan's mode polishes have done, so that none is
// done twice. The candidates of one plan meet the same schedule from the same controls
// again and again (on random-2011-087, 168 of its 283 polish solves were repeats):
// whole polishes repeat when two candidates carry the same controls, and the rounds
// of one candidate revisit their neighbours. A solve is deterministic, so a repeat's
// answer is the first one's to the bit, and the plan does not change.
//
// One memo serves one reference plant, one problem and one SchedulePolishOptions (but
// for the deadline, cancel flag and progress callback): its key is only what differs
// between the solves of one polish_cheapest call, the schedule, the start controls
// and whether the mode rows are on. polish_schedule refuses a memo made for another
// plant or problem object. Solves that a deadline or cancel flag stopped are not kept.
// Safe to share between the pool's threads.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "ankle/analytic_dynamics.h"
#include "ankle/problem.h"
#include "ankle/scheduled_dynamics.h"
#include "engine/augmented_lagrangian.h"

namespace has {

// One solve's answer: the augmented-Lagrangian result and its controls' hard-law cost.
struct PolishSolve {
  engine::AugmentedLagrangianResult<kStateDim, kControlDim> solve;
  double cost = 0.0;
};

class PolishMemo {
 public:
  PolishMemo(const AnalyticDynamics& reference, const OptimalControlProblem& problem)
      : reference_(&reference), problem_(&problem) {}
  PolishMemo(const PolishMemo&) = delete;
  PolishMemo& operator=(const PolishMemo&) = delete;

  bool serves(const AnalyticDynamics& reference, const OptimalControlProblem& problem) const {
    return &reference == reference_ && &problem == problem_;
  }
  // The answer recorded for this solve, or null.
  std::shared_ptr<const PolishSolve> find(const TautSchedule& schedule, const std::vector<Control>& controls,
                                          bool rows) const;
  void insert(const TautSchedule& schedule, const std::vector<Control>& controls, bool rows,
              std::shared_ptr<const PolishSolve> answer);
  int size() const;

 private:
  static std::string key(const TautSchedule& schedule, const std::vector<Control>& controls, bool rows);

  const AnalyticDynamics* reference_;
  const OptimalControlProblem* problem_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<const PolishSolve>> answers_;
};

}  // namespace has
