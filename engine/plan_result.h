// What a search over several starts returns and how it reports while it runs: the
// contract between a plant's search (e.g. ankle/best_optimum.h) and the planner thread.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/ilqg.h"
#include "engine/thread_pool.h"

namespace has::engine {

// One stage of a start's continuation: solved at `parameter` (the ankle: the smooth
// slack flag's width), its cost under that stage's own problem.
struct StageReport {
  double parameter = 0.0;
  double cost = 0.0;
  int iterations = 0;
  IlqgTermination termination = IlqgTermination::kMaxIterations;
};

struct StartReport {
  std::string label;  // "zero", "co-contraction 0.3", "from motor", ...
  double cost = 0.0;  // under the requested problem
  int iterations = 0; // solver iterations over all of the start's stages
  IlqgTermination termination = IlqgTermination::kMaxIterations;
  std::vector<StageReport> stages;  // the continuation's stages in order, before the final solve
  std::string joined;  // a search that stopped where an earlier one had been: that one's label
};

template <int NX, int NU>
struct PlanResult {
  IlqgResult<NX, NU> best;       // its cost_history and iterations cover the winning start only
  std::string best_start;
  std::vector<StartReport> starts;  // the requested problem's starts that have finished
  double total_ms = 0.0;         // every start included
  bool cancelled = false;        // a start was cancelled (IlqgOptions::cancel): incomplete
  bool budget_exhausted = false; // the time budget stopped a start: the best found in time
};

template <int NX, int NU>
struct PlanHooks {
  ThreadPool* pool = nullptr;  // null: ThreadPool::shared()
  ThreadPool& pool_to_use() const { return pool ? *pool : ThreadPool::shared(); }
  // Called, one call at a time, from the solving threads each time a finished start
  // is cheaper than the best so far (the first one included; a tie is no improvement);
  // `so_far` lists the starts finished until then.
  std::function<void(const PlanResult<NX, NU>& so_far)> on_improvement;
  // Called from the solving threads after each accepted iteration of any start.
  std::function<void(const std::string& start, int iteration, double cost)> on_progress;
};

}  // namespace has::engine
