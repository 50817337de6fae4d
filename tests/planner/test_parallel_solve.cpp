// Work a solve offers to the pool (engine/offered_task.h) and the solver that offers
// it (IlqgOptions::pool): a worker runs an offered task or the owner takes it back,
// never both, and a solve that shares its derivatives and line-search trials with a
// worker gives the serial solve to the bit; so do trials paired on the solving
// thread. In test_planner, so ThreadSanitizer runs it too: the solver's two threads
// must share nothing but what they read.
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <utility>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "../engine/paper_problem.h"
#include "ankle/ilqg.h"
#include "ankle/mujoco_dynamics.h"
#include "ankle/schedule_polish.h"
#include "engine/offered_task.h"
#include "engine/thread_pool.h"

namespace has {
namespace {

using namespace std::chrono_literals;

// Whether `happened` comes true within 10 s (a broken pool fails here, not by a hang).
template <class Predicate>
bool eventually(Predicate happened) {
  const auto give_up = std::chrono::steady_clock::now() + 10s;
  while (!happened()) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

// Runs a task through the pool: every offer queued before it has been taken off the
// queue by then (takers take offers first), so a stale entry has had its chance to run.
void drain(ThreadPool& pool) {
  TaskGroup group(pool);
  group.run([] {});
  group.wait();
}

// Blocks the pool's only worker until released, so that an offer stays queued.
class BusyWorker {
 public:
  explicit BusyWorker(ThreadPool& pool) : group_(pool) {
    group_.run([this] {
      started_ = true;
      while (!released_) std::this_thread::sleep_for(1ms);
    });
    if (!eventually([&] { return started_.load(); })) {
      released_ = true;  // so that the group's wait does not spin on it
      throw std::runtime_error("the pool's worker never started a task");
    }
  }
  ~BusyWorker() {
    released_ = true;
    group_.wait();
  }

 private:
  std::atomic<bool> started_{false}, released_{false};
  TaskGroup group_;
};

// Catches an owner that waits for a worker that never comes (a busy pool), and a body
// that runs twice or on a worker after it was taken back.
TEST(OfferedTask, TheOwnerRunsItWhenNoWorkerHasStartedIt) {
  ThreadPool pool(1);
  std::atomic<int> runs{0};
  std::thread::id ran_on;
  {
    BusyWorker busy(pool);
    OfferedTask task(pool, [&] {
      ++runs;
      ran_on = std::this_thread::get_id();
    });
    task.join();
    EXPECT_EQ(runs.load(), 1);
    EXPECT_EQ(ran_on, std::this_thread::get_id());
  }  // the worker is free now and pops the stale entry
  drain(pool);
  EXPECT_EQ(runs.load(), 1);
}

TEST(OfferedTask, ACancelledTaskNeverRuns) {
  ThreadPool pool(1);
  std::atomic<int> runs{0};
  {
    BusyWorker busy(pool);
    OfferedTask task(pool, [&] { ++runs; });
    EXPECT_FALSE(task.cancel());
  }
  drain(pool);
  EXPECT_EQ(runs.load(), 0);
}

// Catches a cancel or join that returns while the worker is still writing, and a
// cancel that hides that the body ran.
TEST(OfferedTask, AStartedTaskIsWaitedForAndReported) {
  ThreadPool pool(1);
  std::atomic<bool> started{false};
  int written = 0;  // plain: TSan sees a race if cancel() returns before the write
  OfferedTask task(pool, [&] {
    started = true;
    std::this_thread::sleep_for(20ms);
    written = 7;
  });
  ASSERT_TRUE(eventually([&] { return started.load(); })) << "the idle worker never took the offer";
  EXPECT_TRUE(task.cancel());
  EXPECT_EQ(written, 7);
}

// A plant that counts the steps and linearisations its clones make: the work the
// solver split off (a worker's, or the owner's when it took the offer back).
class CloneCounting final : public DynamicsModel {
 public:
  struct Counts {
    std::atomic<long> steps{0}, linearizations{0};
  };
  CloneCounting(std::unique_ptr<DynamicsModel> inner, Counts* counts) : inner_(std::move(inner)), counts_(counts) {}
  State step(const State& x, const Control& u) override {
    if (counts_) ++counts_->steps;
    return inner_->step(x, u);
  }
  void linearize(const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) override {
    if (counts_) ++counts_->linearizations;
    inner_->linearize(x, u, A, B);
  }
  double dt() const override { return inner_->dt(); }
  void set_slack(SlackLaw law, double width) override { inner_->set_slack(law, width); }
  std::unique_ptr<DynamicsModel> clone_model() const override {
    return std::make_unique<CloneCounting>(inner_->clone_model(), clone_counts_);
  }
  void count_clones_in(Counts* counts) { clone_counts_ = counts; }

 private:
  std::unique_ptr<DynamicsModel> inner_;
  Counts* counts_;                  // null for the original: only clones count
  Counts* clone_counts_ = nullptr;
};

// Catches a waiter that never runs offers (or only tasks), and an idle count that
// misses a sleeping waiter, which would keep every offer from being made.
TEST(ThreadPool, AThreadWaitingForSomethingElseRunsOffersAndCountsAsIdle) {
  ThreadPool pool(0);
  std::mutex mutex;
  std::condition_variable cv;
  bool finished = false;
  std::thread::id waiter_id, ran_on;
  std::thread waiter([&] {
    waiter_id = std::this_thread::get_id();
    std::unique_lock<std::mutex> lock(mutex);
    pool.wait_running_offers(lock, cv, [&] { return finished; });
  });
  const bool counted_idle = eventually([&] { return pool.idle_workers() > 0; });
  std::atomic<bool> started{false};
  OfferedTask task(pool, [&] {
    ran_on = std::this_thread::get_id();
    started = true;
  });
  const bool taken = eventually([&] { return started.load(); });
  task.join();  // runs it here if the waiter never took it
  {
    std::lock_guard<std::mutex> lock(mutex);
    finished = true;
  }
  cv.notify_all();
  waiter.join();
  EXPECT_TRUE(counted_idle);
  EXPECT_TRUE(taken);
  EXPECT_EQ(ran_on, waiter_id);
  EXPECT_NE(ran_on, std::this_thread::get_id());
}

// Catches an offer made with no thread to take it, and one refused while a worker
// waits on a machine with a core to spare.
TEST(ThreadPool, ACoreIsIdleOnlyWhileAThreadWaitsAndFewerThanTheCoresCompute) {
  const bool spare_core = std::thread::hardware_concurrency() > 1;  // this thread computes
  ThreadPool pool(1);
  ASSERT_TRUE(eventually([&] { return pool.idle_workers() > 0; }));
  EXPECT_EQ(pool.has_idle_core(), spare_core);
  BusyWorker busy(pool);
  EXPECT_EQ(pool.idle_workers(), 0);
  EXPECT_FALSE(pool.has_idle_core());
}

void expect_identical(const IlqgResult& a, const IlqgResult& b) {
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.termination, b.termination);
  EXPECT_EQ(a.cost_history, b.cost_history);
  ASSERT_EQ(a.accepted_steps.size(), b.accepted_steps.size());
  for (std::size_t k = 0; k < a.accepted_steps.size(); ++k) {
    EXPECT_EQ(a.accepted_steps[k].alpha, b.accepted_steps[k].alpha) << k;
  }
  ASSERT_EQ(a.plan.states.size(), b.plan.states.size());
  for (std::size_t k = 0; k < a.plan.controls.size(); ++k) {
    EXPECT_EQ(a.plan.controls[k], b.plan.controls[k]) << k;
    EXPECT_EQ(a.plan.gains[k], b.plan.gains[k]) << k;
    EXPECT_EQ(a.plan.states[k + 1], b.plan.states[k + 1]) << k;
  }
}

// The accepted steps shorter than the full step whose number of halvings has the
// given parity: odd (1/2, 1/8, ...) is a worker pair's second trial and an interleaved
// pair's first; even (1/4, 1/16, ...) an interleaved pair's second.
int accepted_with_halvings(const IlqgResult& r, int parity) {
  int count = 0;
  for (const AcceptedStep& s : r.accepted_steps) {
    const long halvings = std::lround(-std::log2(s.alpha));
    count += halvings > 0 && halvings % 2 == parity;
  }
  return count;
}

// Case 1 hybrid from zero controls, solved serially and again with `pool`'s worker
// sharing the work (the analytic plant too: pool_min_rollout_ms = 0).
std::pair<IlqgResult, IlqgResult> serial_and_shared(DynamicsModel& dynamics, const IlqgOptions& serial,
                                                    ThreadPool& pool) {
  const OptimalControlProblem problem = test::paper_problem(test::kCase1, ActuatorSet::kHybrid);
  IlqgOptions shared = serial;
  shared.pool = &pool;
  shared.pool_min_rollout_ms = 0.0;
  return {solve_ilqg(dynamics, problem, test::zero_controls(), serial),
          solve_ilqg(dynamics, problem, test::zero_controls(), shared)};
}

// Case 1 hybrid under the hard law: many failed line searches (all 12 trials, six
// pairs) and steps accepted at either trial of a pair. A pair judged out of order, a
// worker's trial left in the wrong buffers, a half of the derivatives missed or done
// on the wrong knots, or a clone that differs from the plant changes the iterates.
// pool_min_rollout_ms = 0 makes the analytic plant share its work too.
TEST(ParallelSolve, SharingWithAWorkerGivesTheSerialSolveBitForBit) {
  ThreadPool pool(1);
  CloneCounting::Counts split_off;
  CloneCounting dynamics(std::make_unique<AnalyticDynamics>(test::analytic_dynamics(SlackLaw::kHard, 0.01)),
                         nullptr);
  dynamics.count_clones_in(&split_off);
  IlqgOptions serial;
  serial.max_iterations = 60;
  const auto [a, b] = serial_and_shared(dynamics, serial, pool);
  expect_identical(b, a);
  // The split path was taken: the clone rolled out trials and linearised knots.
  EXPECT_GT(split_off.steps.load(), 0);
  EXPECT_GT(split_off.linearizations.load(), 0);
  EXPECT_GT(accepted_with_halvings(a, 1), 0);  // the worker's trials were the accepted ones at times
  EXPECT_LT(a.accepted_steps.size(), static_cast<std::size_t>(a.iterations));  // and failures
}

// Without a worker, a fast plant's trials after the full step go in interleaved pairs
// (r, r^2), (r^3, r^4), ... on the solving thread (IlqgOptions::interleave_trial_pairs).
// Case 1 hybrid under the hard law accepts steps at either trial of such a pair and
// fails whole line searches. A pair judged out of order, its second trial's buffers
// not swapped in, or a trial rolled out with the other's alpha changes the iterates.
TEST(TrialPairs, InterleavedGiveTheOneAtATimeSolveBitForBit) {
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  const OptimalControlProblem problem = test::paper_problem(test::kCase1, ActuatorSet::kHybrid);
  IlqgOptions one_at_a_time;
  one_at_a_time.max_iterations = 60;
  one_at_a_time.interleave_trial_pairs = false;
  IlqgOptions interleaved = one_at_a_time;
  interleaved.interleave_trial_pairs = true;
  const IlqgResult a = solve_ilqg(dynamics, problem, test::zero_controls(), one_at_a_time);
  const IlqgResult b = solve_ilqg(dynamics, problem, test::zero_controls(), interleaved);
  expect_identical(b, a);
  EXPECT_GT(accepted_with_halvings(a, 1), 0);  // a pair's first
  EXPECT_GT(accepted_with_halvings(a, 0), 0);  // a pair's second
  EXPECT_LT(a.accepted_steps.size(), static_cast<std::size_t>(a.iterations));  // failed searches too
}

// True when alpha is ratio^j for a whole j in [0, steps), to rounding.
bool on_the_schedule(double alpha, double ratio, int steps) {
  const double j = std::log(alpha) / std::log(ratio);
  return std::abs(j - std::round(j)) < 1e-9 && std::round(j) >= 0.0 && std::round(j) < steps;
}

// Another line-search schedule (IlqgOptions::line_search_ratio 0.3, 6 trials, as an MPC
// setting might use): every accepted alpha is a power of 0.3 below 0.3^6, at least one
// is shorter than the full step, and the shared solve is still the serial one. Catches
// the ratio ignored (alphas of 1/2) by the serial loop or by a pair's second trial.
TEST(ParallelSolve, ALineSearchRatioSetsEveryTrialsAlpha) {
  ThreadPool pool(1);
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  IlqgOptions serial;
  serial.max_iterations = 60;
  serial.line_search_steps = 6;
  serial.line_search_ratio = 0.3;
  const auto [a, b] = serial_and_shared(dynamics, serial, pool);
  expect_identical(b, a);
  int shorter = 0;
  for (const AcceptedStep& s : a.accepted_steps) {
    EXPECT_TRUE(on_the_schedule(s.alpha, 0.3, 6)) << s.alpha;
    shorter += s.alpha < 1.0;
  }
  EXPECT_GT(shorter, 0);
}

// The feasibility-driven start: the gapped iterations keep a serial line search (their
// trials write shared gap state), the derivatives are still shared.
TEST(ParallelSolve, AFeasibilityDrivenSolveSharedIsTheSerialOne) {
  ThreadPool pool(1);
  AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  const OptimalControlProblem problem = test::paper_problem(test::kCase2, ActuatorSet::kHybrid);
  std::vector<State> line(test::kHorizon + 1);
  for (int k = 0; k <= test::kHorizon; ++k) line[k] = (1.0 - k / double(test::kHorizon)) * test::kCase2;
  IlqgOptions serial;
  serial.max_iterations = 40;
  IlqgOptions shared = serial;
  shared.pool = &pool;
  shared.pool_min_rollout_ms = 0.0;
  const IlqgResult a = solve_fddp(dynamics, problem, line, test::zero_controls(), serial);
  const IlqgResult b = solve_fddp(dynamics, problem, line, test::zero_controls(), shared);
  expect_identical(b, a);
  ASSERT_FALSE(a.accepted_steps.empty());
  EXPECT_FALSE(a.accepted_steps.front().feasible);  // it did start gapped
}

// The back-end the pool is for: MuJoCo's finite differences on a clone of the model
// (its own mjData) must equal those on the original.
TEST(ParallelSolve, MujocoSolveSharedIsTheSerialOne) {
  ThreadPool pool(1);
  MujocoDynamics dynamics(test::ankle_model(), test::kDt);
  const OptimalControlProblem problem = test::paper_problem(test::kCase1, ActuatorSet::kHybrid);
  IlqgOptions serial;
  serial.max_iterations = 12;
  IlqgOptions shared = serial;
  shared.pool = &pool;
  const IlqgResult a = solve_ilqg(dynamics, problem, test::zero_controls(), serial);
  const IlqgResult b = solve_ilqg(dynamics, problem, test::zero_controls(), shared);
  expect_identical(b, a);
}

// The mode polish's neighbours in pairs (SchedulePolishOptions, solve.ilqg.pool):
// judged in the serial order, so the same neighbours are solved and the same
// incumbents kept. A pair's second judged first, recorded when the first was kept, or
// counted in the wrong place changes the cost, the solves or the iterations.
TEST(ParallelSolve, AModePolishInPairsIsTheSerialOne) {
  ThreadPool pool(1);
  AnalyticDynamics hard = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  const OptimalControlProblem problem = test::paper_problem(test::kCase1, ActuatorSet::kPneumaticOnly);
  const std::vector<Control> controls(test::kHorizon, Control(0.45, 0.15, 0.0));
  SchedulePolishOptions serial;
  serial.max_solves = 8;
  SchedulePolishOptions paired = serial;
  paired.solve.ilqg.pool = &pool;
  const SchedulePolishResult a = polish_schedule(hard, problem, controls, serial);
  ASSERT_TRUE(eventually([&] { return pool.idle_workers() > 0; }));
  const SchedulePolishResult b = polish_schedule(hard, problem, controls, paired);
  EXPECT_EQ(b.cost, a.cost);
  EXPECT_EQ(b.controls, a.controls);
  EXPECT_EQ(b.solves, a.solves);
  EXPECT_EQ(b.iterations, a.iterations);
  EXPECT_EQ(b.flips_kept, a.flips_kept);
  EXPECT_EQ(a.offered_ahead, 0);
  EXPECT_GT(b.offered_ahead, 0);
  EXPECT_GT(a.flips_kept, 0);               // an incumbent changed,
  EXPECT_GT(a.solves, a.flips_kept + 1);    // and neighbours were rejected too
}

}  // namespace
}  // namespace has
