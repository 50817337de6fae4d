// ILQG (Todorov and Li 2005; paper Sec. III-B, eqs. 11 to 18) with the control limits
// of control-limited DDP (Tassa, Mansard and Todorov 2014): each iteration linearises
// the dynamics along the current trajectory, runs a backward Riccati pass whose
// feedforward term solves a box QP (feedback rows of clamped controls are zero), and
// a forward pass with a backtracking line search on the true cost. The backward pass
// is regularised in the Levenberg-Marquardt manner of Tassa, Erez and Todorov 2012
// (V_xx + mu I), with mu raised when a pass fails and lowered after a success.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <string_view>
#include <vector>

#include "engine/plant.h"
#include "engine/problem.h"
#include "engine/trajectory.h"

namespace has {
class ThreadPool;
}

namespace has::engine {

struct IlqgOptions {
  int max_iterations = 300;
  double cost_tolerance = 1e-9;      // stop when the relative cost decrease is below this
  // ... and, when set, only if the quadratic model's full step also promises less than
  // cost_tolerance: a step the line search cut to alpha = 2^-10 gains little without
  // the plan being converged (seen on the smooth law's narrow widths, docs/optimality.md).
  bool cost_test_needs_full_step_model = false;
  double gradient_tolerance = 1e-7;  // stop when the feedforward step (relative to u) is below this
  double mu_initial = 1e-6;
  double mu_min = 1e-8;
  double mu_max = 1e10;
  double mu_factor = 1.6;
  double armijo = 1e-4;              // accept a step that gains this fraction of the predicted decrease
  int line_search_steps = 12;        // alpha = 1, r, ..., r^11
  double line_search_ratio = 0.5;    // r: each trial's alpha over the one before, in (0, 1)
  // For a fast plant (its initial rollout below pool_min_rollout_ms), the trials after
  // the full step go in pairs (alpha, r alpha), interleaved knot by knot on the solving
  // thread: two independent chains of steps overlap in the core. The result is the
  // same to the bit either way; false only to measure what it saves.
  bool interleave_trial_pairs = true;
  const std::atomic<bool>* cancel = nullptr;  // a set flag stops the solve at the next iteration
  // A second such flag, for a solve that two parties may stop: a speculative solve is
  // dropped by its owner (abandon) and still stops when the plan is cancelled.
  const std::atomic<bool>* abandon = nullptr;
  // The solve stops at the first iteration past this instant (a plan's time budget).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  // Given a pool: while it has an idle core (ThreadPool::has_idle_core), each
  // iteration's derivatives go in two halves and its line-search trials in pairs
  // (alpha, r alpha), one half or trial on an idle thread with a clone of the plant,
  // the other on the solving thread (engine/offered_task.h). The result is the serial
  // one to the bit: the trials are judged in the serial order. An offer costs
  // microseconds, so this is done only for a plant whose initial rollout took at least
  // pool_min_rollout_ms (MuJoCo's steps take about 0.2 ms a horizon, the analytic
  // model's 5 us).
  ThreadPool* pool = nullptr;
  double pool_min_rollout_ms = 0.05;
  // The returned gains come from one more backward pass, at the final trajectory (see
  // IlqgResult::plan). false skips it, and the plan's gains are zero: an open-loop plan,
  // the rest of the result the same to the bit. For a caller that applies only the
  // first control, from the plan's own x0, where the gains multiply a zero state error
  // (MPC re-planning every control step, sim/closed_loop.cpp).
  bool final_gains = true;
  // Called after every accepted iteration with (iterations so far, cost): progress for
  // a terminal or a panel. Runs on the solving thread; keep it short.
  std::function<void(int, double)> on_iteration;
};

enum class IlqgTermination {
  kCostConverged,         // relative cost decrease below cost_tolerance
  kGradientConverged,     // the optimal feedforward step vanished
  kNoDescent,             // no step decreased the cost even at mu_max: a (possibly non-smooth) local minimum
  kMaxIterations,
  kCancelled,
  kNonFiniteStart,        // the initial rollout diverged
  kTimeBudget,            // options.deadline passed: the best iterate so far is returned
};
std::string_view to_string(IlqgTermination reason);
bool is_converged(IlqgTermination reason);

// Wall time per phase, summed over the solve.
struct IlqgTiming {
  double rollout_ms = 0.0;      // the initial rollout
  double derivatives_ms = 0.0;  // A_k, B_k along the trajectory
  double backward_ms = 0.0;
  double line_search_ms = 0.0;  // forward passes
};

// One accepted line-search step: what the Armijo rule judged. The cost it reached is
// the matching entry of cost_history (the one after it).
struct AcceptedStep {
  double alpha = 1.0;
  double predicted = 0.0;  // the quadratic model's decrease at alpha
  bool feasible = true;    // taken from a rollout (not from FDDP's gapped guess)
};

template <int NX, int NU>
struct IlqgResult {
  Trajectory<NX, NU> plan;                   // final trajectory with the gains of a backward pass at it (zero without final_gains)
  double cost = 0.0;
  std::vector<double> cost_history;   // cost of the initial rollout, then of each accepted iteration
  std::vector<AcceptedStep> accepted_steps;  // one per accepted iteration, in order
  int iterations = 0;                 // backward passes that led to a line search
  IlqgTermination termination = IlqgTermination::kMaxIterations;
  double solve_ms = 0.0;
  double mu = 0.0;                    // the regularisation when it stopped
  double feedforward_norm = 0.0;      // the last relative feedforward step
  IlqgTiming timing;
};

// The solver's storage per knot (A_k, B_k, the feedforward terms and gains, the line
// search's trial rollouts), for a caller that solves again and again (MPC re-plans every
// control step): a solve given one reuses its vectors instead of allocating them anew.
// Scratch only: a solve overwrites every entry it reads (the feedforward terms, the
// box QP's warm starts, start from zero as without a workspace), so the result does
// not depend on what an earlier solve left in it. One workspace per thread.
template <int NX, int NU>
struct IlqgWorkspace {
  using D = Dims<NX, NU>;
  std::vector<typename D::StateMatrix> A;
  std::vector<typename D::ControlMatrix> B;
  std::vector<typename D::Control> feedforward;
  std::vector<typename D::FeedbackGain> gains;
  std::vector<typename D::State> trial_states;
  std::vector<typename D::Control> trial_controls;
  std::vector<typename D::State> pair_states;  // a trial pair's second
  std::vector<typename D::Control> pair_controls;
};

// Solves from the given initial control sequence (horizon entries; projected into the
// problem's box first). The plant is used, not copied; so is `workspace`, if given. The
// definitions are in engine/ilqg_solver.h: a plant's adapter instantiates them once for
// its dimensions.
template <int NX, int NU>
IlqgResult<NX, NU> solve_ilqg(Plant<NX, NU>& plant, const Problem<NX, NU>& problem,
                              const std::vector<typename Dims<NX, NU>::Control>& initial_controls,
                              const IlqgOptions& options = {},
                              IlqgWorkspace<NX, NU>* workspace = nullptr);

// Feasibility-driven DDP (Mastalli et al. 2020, Crocoddyl's FDDP) with the same box
// and regularisation: starts from a state-trajectory guess (N + 1 states; the first is
// replaced by x0) that need not be a rollout of the controls. The linearisation then
// happens along the guess, e.g. with the strings taut where a rollout would leave them
// slack. Gaps close by the fraction alpha of each accepted step, all of them at the
// first full step; from then on it is solve_ilqg. The result is always a rollout of its
// controls (a solve that stops with gaps left is rolled out before it returns), and its
// cost_history starts with the costs of infeasible iterates, measured on their states.
template <int NX, int NU>
IlqgResult<NX, NU> solve_fddp(Plant<NX, NU>& plant, const Problem<NX, NU>& problem,
                              const std::vector<typename Dims<NX, NU>::State>& initial_states,
                              const std::vector<typename Dims<NX, NU>::Control>& initial_controls,
                              const IlqgOptions& options = {});

// Rolls a control sequence out from x0 (no feedback); returns N + 1 states.
template <int NX, int NU>
std::vector<typename Dims<NX, NU>::State> rollout(Plant<NX, NU>& plant,
                                                  const typename Dims<NX, NU>::State& x0,
                                                  const std::vector<typename Dims<NX, NU>::Control>& controls);

}  // namespace has::engine
