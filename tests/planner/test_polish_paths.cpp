// PolishPaths (ankle/polish_paths.h): which earlier polish a polish joins, and that
// its answer waits for every polish it may join, so plans do not depend on timing.
#include "ankle/polish_paths.h"
#include "engine/thread_pool.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace has {
namespace {

// Three knots; distinct schedules by their modes.
TautSchedule schedule(bool a, bool b, bool c) { return {{a, !a}, {b, !b}, {c, !c}}; }

// A polish at `s` with the same cost and budget as every other, unless told otherwise.
PolishPoint at(const TautSchedule& s, double cost = 2.5e-4, int solves_left = 17, int rounds_left = 1) {
  return {s, cost, solves_left, rounds_left};
}

// Catches a join of the polish just before (k - 1, which may be running at the same
// time), a join of a later polish, a polish answered from its own path, and a join
// that names any polish but the first whose path holds the schedule.
TEST(PolishPaths, JoinsTheFirstPolishAtLeastTwoPlacesBeforeWhosePathHoldsTheSchedule) {
  const TautSchedule a = schedule(true, true, false), b = schedule(true, false, false),
                     c = schedule(false, false, true), d = schedule(false, true, true),
                     e = schedule(false, true, false);
  PolishPaths paths(5);
  EXPECT_EQ(paths.join(0, at(a)), -1);
  EXPECT_EQ(paths.join(0, at(b)), -1);
  paths.done(0);
  EXPECT_EQ(paths.join(1, at(a)), -1) << "polish 1 may run beside polish 0: it must not join it";
  EXPECT_EQ(paths.join(1, at(c)), -1);
  EXPECT_EQ(paths.join(1, at(c)), -1) << "a polish is not answered from its own path";
  paths.done(1);
  EXPECT_EQ(paths.join(2, at(c)), -1) << "polish 1's path is not polish 2's to join";
  EXPECT_EQ(paths.join(2, at(e)), -1);
  EXPECT_EQ(paths.join(2, at(b)), 0);
  paths.done(2);
  EXPECT_EQ(paths.join(3, at(a)), 0) << "both 0 and 1 passed a: the first of them";
  EXPECT_EQ(paths.join(3, at(c)), 1);
  EXPECT_EQ(paths.join(3, at(d)), -1);
  paths.done(3);
  EXPECT_EQ(paths.join(4, at(d)), -1) << "polish 3 is too close to polish 4";
  EXPECT_EQ(paths.join(4, at(e)), 2);
  EXPECT_EQ(paths.join(4, at(c)), 1) << "polishes 1 and 2 passed c: the first of them";
  EXPECT_EQ(paths.joined(4), 1) << "the last join is the one that stopped it";
  EXPECT_EQ(paths.joined(2), 0);
  EXPECT_EQ(paths.joined(1), -1);
  paths.done(4);
  EXPECT_THROW(paths.join(5, at(a)), std::out_of_range);
  EXPECT_THROW(paths.done(-1), std::out_of_range);
}

// From a schedule on, a polish's search depends on where in the fixed-schedule
// optimum its solve ended and on how much of its budget is left. On random-2011-173 a
// polish that met an earlier one's schedule at a cost 2e-10 apart, but with 20 more
// solves left, went on to a plan 1.6 % cheaper than the earlier one's. So a join needs
// the same cost to kSameCost and an earlier polish that had at least the budget left.
// Catches a join on the schedule alone, at a cost further apart, or from a polish that
// had less of either budget left.
TEST(PolishPaths, JoinsOnlyAtTheSameCostFromAPolishWithAtLeastTheBudgetLeft) {
  const TautSchedule a = schedule(true, false, false), b = schedule(false, true, true);
  const double cost = 3.7e-3;
  PolishPaths paths(8);
  EXPECT_EQ(paths.join(0, at(a, cost, 12, 1)), -1);
  EXPECT_EQ(paths.join(0, at(b, cost, 4, 0)), -1);
  paths.done(0);
  paths.done(1);
  EXPECT_EQ(paths.join(2, at(a, cost * (1.0 + 3.0 * PolishPaths::kSameCost), 12, 1)), -1) << "another cost";
  paths.done(2);
  EXPECT_EQ(paths.join(3, at(a, cost * (1.0 - 3.0 * PolishPaths::kSameCost), 12, 1)), -1) << "another cost";
  paths.done(3);
  EXPECT_EQ(paths.join(4, at(a, cost * (1.0 + 0.3 * PolishPaths::kSameCost), 12, 1)), 0);
  paths.done(4);
  EXPECT_EQ(paths.join(5, at(a, cost, 13, 1)), -1) << "polish 0 had fewer solves left here";
  paths.done(5);
  EXPECT_EQ(paths.join(6, at(a, cost, 12, 2)), -1) << "polish 0 had fewer rounds left here";
  paths.done(6);
  EXPECT_EQ(paths.join(7, at(b, cost, 3, 0)), 0) << "polish 0 had more solves left: it searched further";
  EXPECT_EQ(paths.join(7, at(a, cost * (1.0 + 3.0 * PolishPaths::kSameCost), 11, 1)), 2)
      << "polish 2 was here at this cost, with more solves left";
}

// Polish 3 may join polishes 0 and 1: its answer must wait for both, or whether it
// stops would depend on which thread got there first. Catches an answer given while a
// polish it may join still runs (the flag would be set within the 50 ms, which a
// correct PolishPaths never does), and a wait that does not end when they are done.
TEST(PolishPaths, AnswersOnlyWhenEveryPolishItMayJoinIsDone) {
  const TautSchedule a = schedule(true, false, true);
  PolishPaths paths(4);
  EXPECT_EQ(paths.join(0, at(schedule(false, false, false))), -1);
  paths.done(0);
  std::atomic<bool> answered{false};
  std::atomic<int> answer{-2};
  std::thread third([&] {
    answer = paths.join(3, at(a));
    answered = true;
  });
  EXPECT_EQ(paths.join(2, at(a)), -1) << "polish 2 may join polish 0 only, which is done";
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(answered) << "polish 3 was answered while polish 1 still ran";
  EXPECT_EQ(paths.join(1, at(a)), -1);
  paths.done(1);
  third.join();
  EXPECT_TRUE(answered);
  EXPECT_EQ(answer, 1) << "polish 1 reached a before it was done";
}

// Polishes as plan_best runs them: each a task on the pool, walking its own path of
// schedules (drawn from a few, so paths meet) and stopping where it joins. On two
// workers the joins must be those of the same polishes run one after another (a pool
// of no workers runs them on the waiting thread in order). Catches joins that depend
// on timing, a deadlock between waiting polishes (the test would hang), and, under
// ThreadSanitizer (scripts/test.sh), an unguarded path.
TEST(PolishPaths, OnTwoThreadsJoinsAsOneAfterAnother) {
  constexpr int kPolishes = 16, kSteps = 6;
  const std::vector<TautSchedule> schedules = {schedule(true, true, true), schedule(true, false, true),
                                               schedule(false, false, true), schedule(false, true, false),
                                               schedule(true, true, false), schedule(false, false, false)};
  auto run = [&](ThreadPool& pool) {
    PolishPaths paths(kPolishes);
    std::vector<std::vector<int>> answers(kPolishes);
    TaskGroup group(pool);
    for (int k = 0; k < kPolishes; ++k) {
      group.run([&, k] {
        std::uint32_t state = 2654435761u * static_cast<std::uint32_t>(k + 1);
        for (int step = 0; step < kSteps; ++step) {
          state = state * 1664525u + 1013904223u;
          const int j = paths.join(k, at(schedules[(state >> 16) % schedules.size()]));
          answers[static_cast<std::size_t>(k)].push_back(j);
          if (j >= 0) break;
          if (k % 3 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));  // some polishes are slow
        }
        paths.done(k);
      });
    }
    group.wait();
    return answers;
  };
  ThreadPool none(0), two(2);
  const std::vector<std::vector<int>> in_order = run(none);
  int joins = 0;
  for (const std::vector<int>& a : in_order) joins += a.back() >= 0;
  ASSERT_GE(joins, 4) << "too few paths meet: the test shows little";
  for (int pass = 0; pass < 5; ++pass) EXPECT_EQ(run(two), in_order) << "pass " << pass;
}

}  // namespace
}  // namespace has
