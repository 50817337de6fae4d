// The incumbents that one plan's mode polishes have passed through, so that a polish
// reaching a point an earlier polish already passed stops there instead of walking
// the rest of that polish's path again. On random-2011-030 (hybrid) eleven of the
// pneumatic set's fourteen polishes went through the same schedule and ended at the
// same cost to ten digits, each after some 25 000 ILQG iterations.
//
// What a polish does from an incumbent on depends on more than its schedule: on where
// in the fixed-schedule optimum its solve ended (the neighbours' order comes from its
// multipliers and margins) and on how much of its budget is left. On random-2011-173 a
// polish that met an earlier one's schedule at a cost 2e-10 apart, with 20 more solves
// left, went on to a plan 1.6 % cheaper than the earlier one's. So polish k joins
// polish j only where j was at the same schedule, at the same cost to kSameCost, with
// at least k's solves and rounds left: j searched from there at least as far.
//
// Deterministic whatever the threads do: polish k joins only polishes 0..k-2, and
// waits for all of them to finish before its first answer. Two consecutive polishes
// may run at once on the pool's two threads, so neither waits for the other; the
// polishes queued before them started earlier (the pool is first in, first out) and
// never wait on a later one, so the wait ends. Each polish must call done() however it
// ends, or those after it wait forever. A waiting polish runs only offers (which wait
// on nothing), so helping adds no wait of its own.
#pragma once

#include <condition_variable>
#include <map>
#include <mutex>
#include <vector>

#include "ankle/schedule_polish.h"
#include "ankle/scheduled_dynamics.h"
#include "engine/thread_pool.h"

namespace has {

class PolishPaths {
 public:
  // Polish k joins only polishes at least this many places before it.
  static constexpr int kGap = 2;
  // The same incumbent: its hard-law cost within this relative distance, ten times the
  // fixed-schedule solves' cost tolerance (SchedulePolishOptions::default_solve).
  static constexpr double kSameCost = 1e-9;

  // While a polish waits it runs the pool's offers (the other polishes' neighbour
  // solves), if given one.
  explicit PolishPaths(int polishes, ThreadPool* pool = nullptr);
  PolishPaths(const PolishPaths&) = delete;
  PolishPaths& operator=(const PolishPaths&) = delete;

  // Polish k is at `point` (an incumbent). Returns the first polish j <= k - kGap
  // that passed the same point with at least its budget left (k should stop), or -1
  // (recorded as k's, and k goes on). Waits until polishes 0..k-kGap are done.
  int join(int k, const PolishPoint& point);
  // Polish k is finished: its path is complete.
  void done(int k);
  // The polish that k joined, or -1.
  int joined(int k) const;

 private:
  struct Passed {
    double cost;
    int solves_left, rounds_left;
  };
  void check(int k) const;
  static bool covers(const Passed& earlier, const PolishPoint& point);

  ThreadPool* const pool_;  // or null
  mutable std::mutex mutex_;
  std::condition_variable finished_;
  std::vector<std::map<TautSchedule, Passed>> paths_;  // each polish's incumbents
  std::vector<bool> done_;
  std::vector<int> joined_;  // by polish, -1 until it joins
};

}  // namespace has
