// The three actuator sets planned side by side for the current start, as in the paper's
// Fig. 3: one click posts the motor, pneumatic and hybrid plans to three planner threads
// of their own, so they solve in the background while the studio keeps running; the
// phase plane overlays them as they arrive.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include <mujoco/mujoco.h>

#include "app/studio/plan_request.h"
#include "ankle/planner_thread.h"

namespace has::studio {

class Comparison {
 public:
  static constexpr std::array<ActuatorSet, 3> kSets = {
      ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly, ActuatorSet::kHybrid};

  // Posts the three requests (latest wins: an unfinished comparison is replaced).
  void start(const Scenario& settings, const mjModel* planner_model, const PlannerOptions& options);
  void clear();  // forget the results (a planning setting changed)

  bool requested() const { return requested_; }
  bool complete() const;  // every set answered
  // The plan of set i (kSets order), or null while it is being solved or after clear().
  std::shared_ptr<const PublishedPlan> plan(int i) const;
  const State& x0() const { return x0_; }

 private:
  std::array<PlannerThread, 3> threads_;
  std::array<std::uint64_t, 3> ids_{};
  bool requested_ = false;
  State x0_ = State::Zero();
};

}  // namespace has::studio
