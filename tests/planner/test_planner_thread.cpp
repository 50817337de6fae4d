// The planner thread: latest-wins requests, whole plans published, prompt shutdown.
// Run under ThreadSanitizer by the test command (build-tsan).
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>

#include "ankle/analytic_dynamics.h"
#include "ankle/planner_thread.h"

namespace has {
namespace {

// Analytic dynamics that count their steps in a counter shared by all clones.
class CountingDynamics final : public DynamicsModel {
 public:
  explicit CountingDynamics(std::shared_ptr<std::atomic<long>> steps)
      : inner_(paper_parameters(), DiscreteScheme::kExplicitEuler, 0.01), steps_(std::move(steps)) {}
  State step(const State& x, const Control& u) override {
    steps_->fetch_add(1, std::memory_order_relaxed);
    return inner_.step(x, u);
  }
  void linearize(const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) override {
    steps_->fetch_add(1, std::memory_order_relaxed);
    inner_.linearize(x, u, A, B);
  }
  double dt() const override { return inner_.dt(); }
  void set_slack(SlackLaw law, double width) override { inner_.set_slack(law, width); }
  std::unique_ptr<DynamicsModel> clone_model() const override {
    return std::make_unique<CountingDynamics>(*this);
  }

 private:
  AnalyticDynamics inner_;
  std::shared_ptr<std::atomic<long>> steps_;
};

PlanRequest paper_request(double theta0, bool escape, std::shared_ptr<const DynamicsModel> dynamics) {
  PlanRequest r;
  r.problem.x0 = State(theta0, 0.0, 0.0, 0.0, 0.0);
  r.problem.cost.Wx = State(100, 20, 0, 0, 0);
  r.problem.cost.Wu = Control(0.1, 0.1, 1e-4);
  r.dynamics = std::move(dynamics);
  r.escape.enabled = escape;
  return r;
}

// A published plan is whole: sizes, its start, and its cost all agree with its request.
void expect_complete(const PublishedPlan& p) {
  const Trajectory& plan = p.result.best.plan;
  const int n = p.request.problem.horizon;
  ASSERT_EQ(plan.states.size(), static_cast<size_t>(n + 1));
  ASSERT_EQ(plan.controls.size(), static_cast<size_t>(n));
  ASSERT_EQ(plan.gains.size(), static_cast<size_t>(n));
  EXPECT_EQ(plan.states[0], p.request.problem.x0);
  EXPECT_DOUBLE_EQ(p.result.best.cost, p.request.problem.cost.total(plan.states, plan.controls));
}

TEST(PlannerThread, ManyWritersOneReaderEveryPlanWholeAndRequested) {
  auto steps = std::make_shared<std::atomic<long>>(0);
  auto dynamics = std::make_shared<const CountingDynamics>(steps);
  PlannerThread planner;
  std::mutex ids_mutex;
  std::set<std::uint64_t> submitted;
  std::atomic<bool> writers_done{false};
  std::vector<std::uint64_t> seen;
  std::thread reader([&] {
    while (!writers_done.load()) {
      if (auto p = planner.latest()) {
        expect_complete(*p);
        if (seen.empty() || seen.back() != p->request_id) seen.push_back(p->request_id);
      }
      std::this_thread::yield();
    }
  });
  std::vector<std::thread> writers;
  for (int w = 0; w < 3; ++w) {
    writers.emplace_back([&, w] {
      for (int i = 0; i < 15; ++i) {
        const std::uint64_t id = planner.submit(paper_request(-0.2 - 0.05 * w - 0.01 * i, false, dynamics));
        std::lock_guard<std::mutex> lock(ids_mutex);
        submitted.insert(id);
        if (i % 5 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
  }
  for (std::thread& t : writers) t.join();
  const std::uint64_t last = *submitted.rbegin();
  const auto final_plan = planner.wait_for(last, std::chrono::seconds(60));
  writers_done.store(true);
  reader.join();
  ASSERT_NE(final_plan, nullptr);
  EXPECT_EQ(final_plan->request_id, last);  // nothing supersedes the last request
  expect_complete(*final_plan);
  for (std::uint64_t id : seen) EXPECT_TRUE(submitted.count(id)) << "plan for unknown request " << id;
  for (size_t k = 1; k < seen.size(); ++k) EXPECT_LT(seen[k - 1], seen[k]);  // only newer plans replace
  EXPECT_EQ(submitted.size(), 45u);
}

TEST(PlannerThread, NewerRequestSupersedesTheOneInProgress) {
  auto steps = std::make_shared<std::atomic<long>>(0);
  auto dynamics = std::make_shared<const CountingDynamics>(steps);
  PlannerThread planner;
  planner.submit(paper_request(-0.7, true, dynamics));  // the slow default plan
  planner.submit(paper_request(-0.6, true, dynamics));
  const std::uint64_t last = planner.submit(paper_request(-0.5, false, dynamics));
  const auto plan = planner.wait_for(last, std::chrono::seconds(60));
  ASSERT_NE(plan, nullptr);
  EXPECT_EQ(plan->request_id, last);
  EXPECT_DOUBLE_EQ(plan->request.problem.x0[kTheta], -0.5);
  EXPECT_GE(planner.superseded_count(), 1u);
}

TEST(PlannerThread, ShutdownDuringASolveStopsItAtTheNextIteration) {
  // How much work a whole default plan takes, counted in dynamics evaluations.
  auto full_steps = std::make_shared<std::atomic<long>>(0);
  {
    const CountingDynamics counting(full_steps);
    const PlanRequest r = paper_request(-0.7, true, nullptr);
    plan_best(counting, r.problem, r.slack, r.slack_width, r.escape);
  }
  auto steps = std::make_shared<std::atomic<long>>(0);
  auto planner = std::make_unique<PlannerThread>();
  planner->submit(paper_request(-0.7, true, std::make_shared<const CountingDynamics>(steps)));
  while (steps->load() < 1000) std::this_thread::yield();  // the solve is under way
  planner->stop();
  const long at_stop = steps->load();
  // The stopped search never publishes a final plan; a start that finished before the
  // stop may have left its plan (anytime), marked as not final.
  if (const auto published = planner->latest()) {
    EXPECT_FALSE(published->final);
  }
  planner.reset();
  // Stopping costs at most one more ILQG iteration (a few line-search rollouts).
  EXPECT_LT(at_stop, full_steps->load() / 4) << "full plan: " << full_steps->load();
  EXPECT_EQ(steps->load(), at_stop);
}

// Issue 8, item 5: while the search runs, each better plan is published (final =
// false), the progress tells what the solve is doing, and a request that is cancelled
// leaves its best plan so far published.
TEST(PlannerThread, AnytimePlansArePublishedAndACancelledSearchLeavesItsBestSoFar) {
  auto steps = std::make_shared<std::atomic<long>>(0);
  PlannerThread planner;
  const std::uint64_t id = planner.submit(paper_request(-0.7, true, std::make_shared<const CountingDynamics>(steps)));
  std::shared_ptr<const PublishedPlan> anytime;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!anytime && std::chrono::steady_clock::now() < give_up) {
    if (auto p = planner.latest(); p && p->request_id == id) anytime = p;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ASSERT_NE(anytime, nullptr);
  EXPECT_FALSE(anytime->final) << "the first start's plan comes before the search ends";
  expect_complete(*anytime);
  const PlannerProgress progress = planner.progress();
  EXPECT_TRUE(progress.busy);
  EXPECT_EQ(progress.request_id, id);
  EXPECT_FALSE(progress.cost_history.empty());
  EXPECT_FALSE(progress.start.empty());

  planner.cancel();
  while (planner.progress().busy && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_FALSE(planner.progress().busy);
  const auto kept = planner.latest();
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(kept->request_id, id);
  EXPECT_FALSE(kept->final);
  EXPECT_LE(kept->result.best.cost, anytime->result.best.cost) << "only improvements are published";
  EXPECT_GE(planner.superseded_count(), 1u);
}

TEST(PlannerThread, DestructorWithoutRequestsReturns) {
  PlannerThread planner;
  EXPECT_EQ(planner.latest(), nullptr);
  EXPECT_EQ(planner.wait_for(1, std::chrono::milliseconds(1)), nullptr);
}

}  // namespace
}  // namespace has
