// The definitions of engine/ilqg.h's templates. Included once per plant, by the
// translation unit that instantiates them (e.g. ankle/ilqg.cpp), not by users.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/box_qp.h"
#include "engine/ilqg.h"
#include "engine/offered_task.h"

namespace has::engine {
namespace ilqg_detail {

using Clock = std::chrono::steady_clock;

inline double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

template <class State>
bool all_finite(const std::vector<State>& states) {
  for (const State& x : states) if (!x.allFinite()) return false;
  return true;
}

// The value function's expected decrease for a step alpha: -(alpha d1 + alpha^2 d2).
// d1 = sum l'Qu, d2 = sum l'Quu l / 2 over the knots; with gaps, g1 and g2 are
// Crocoddyl's d_g and d_q (the step's terms plus the gaps' own).
struct ExpectedDecrease {
  double d1 = 0.0, d2 = 0.0;
  double g1 = 0.0, g2 = 0.0;
  double at(double alpha) const { return -(alpha * d1 + alpha * alpha * d2); }
};

// One line-search trial as the Armijo rule judged it.
struct Trial {
  bool accepted = false;
  double cost = 0.0;
  double predicted = 0.0;
};

// A round of the line search: one trial, or two (paired) judged in order.
struct Round {
  Trial first, second;
  bool paired = false;
};

template <int NX, int NU>
class IlqgSolver {
 public:
  using D = Dims<NX, NU>;
  using State = typename D::State;
  using Control = typename D::Control;
  using StateMatrix = typename D::StateMatrix;
  using ControlMatrix = typename D::ControlMatrix;
  using FeedbackGain = typename D::FeedbackGain;
  using ControlHessian = typename D::ControlHessian;

  IlqgSolver(Plant<NX, NU>& dynamics, const Problem<NX, NU>& problem, const IlqgOptions& options,
             IlqgWorkspace<NX, NU>* workspace = nullptr)
      : dynamics_(dynamics), problem_(problem), cost_(*problem.cost), options_(options),
        n_(problem.horizon), workspace_(workspace) {
    // The workspace's buffers are taken for the solve (a swap, no copy) and given back
    // by the destructor; the members stay plain vectors, so the loops reach them as before.
    if (workspace_) swap_workspace();
    A_.resize(n_);
    B_.resize(n_);
    feedforward_.assign(n_, Control::Zero());
    gains_.assign(n_, FeedbackGain::Zero());
  }
  ~IlqgSolver() {
    if (workspace_) swap_workspace();
  }
  IlqgSolver(const IlqgSolver&) = delete;
  IlqgSolver& operator=(const IlqgSolver&) = delete;

  IlqgResult<NX, NU> solve(const std::vector<Control>& initial_controls,
                   const std::vector<State>* initial_states);

 private:
  bool initialise(const std::vector<Control>& initial_controls, const std::vector<State>* initial_states);
  bool backward_pass(ExpectedDecrease* expected);
  void linearize_all();
  void linearize_range(Plant<NX, NU>& plant, int begin, int end);
  Plant<NX, NU>* helper();
  bool line_search(const ExpectedDecrease& expected, double* new_cost);
  Round try_round(double alpha, const ExpectedDecrease& expected, bool pairable, bool interleave);
  Trial try_step(Plant<NX, NU>& plant, double alpha, const ExpectedDecrease& expected,
                 std::vector<State>* states, std::vector<Control>* controls);
  void take_step(const Trial& trial, double alpha, double* new_cost);
  Control trial_control(int k, double alpha, const State& x) const;
  void forward_pass(Plant<NX, NU>& plant, double alpha, std::vector<State>* states,
                    std::vector<Control>* controls);
  void forward_pass_pair(Plant<NX, NU>& plant, double alpha_a, double alpha_b);
  Trial judge(double alpha, const ExpectedDecrease& expected, const std::vector<State>& states,
              const std::vector<Control>& controls) const;
  double predicted_decrease(const ExpectedDecrease& expected, double alpha,
                            const std::vector<State>& trial_states) const;
  bool acceptable(double decrease, double predicted) const;
  bool model_sees_convergence(const ExpectedDecrease& expected) const;
  void close_gaps();
  double feedforward_size() const;
  void increase_mu();
  void decrease_mu();
  void finish(IlqgTermination reason, bool derivatives_current);
  void swap_workspace() {
    A_.swap(workspace_->A);
    B_.swap(workspace_->B);
    feedforward_.swap(workspace_->feedforward);
    gains_.swap(workspace_->gains);
    trial_states_.swap(workspace_->trial_states);
    trial_controls_.swap(workspace_->trial_controls);
    pair_states_.swap(workspace_->pair_states);
    pair_controls_.swap(workspace_->pair_controls);
  }

  Plant<NX, NU>& dynamics_;
  const Problem<NX, NU>& problem_;
  const Cost<NX, NU>& cost_;
  const IlqgOptions& options_;
  const int n_;
  IlqgWorkspace<NX, NU>* const workspace_;  // lends the vectors below for the solve, or null
  std::vector<StateMatrix> A_;
  std::vector<ControlMatrix> B_;
  std::vector<Control> feedforward_;
  std::vector<FeedbackGain> gains_;
  std::vector<State> trial_states_;
  std::vector<Control> trial_controls_;
  // A fast plant (initial rollout below pool_min_rollout_ms) interleaves its trial
  // pairs; a slow one offers work, if options.pool is given.
  bool fast_plant_ = false;
  bool offer_work_ = false;
  std::unique_ptr<Plant<NX, NU>> helper_;  // the clone of the plant a worker uses
  // The second trial of a pair (on the worker, or interleaved here).
  std::vector<State> pair_states_;
  std::vector<Control> pair_controls_;
  // Feasibility-driven DDP (Mastalli et al. 2020): while the states are a guess, not a
  // rollout, gaps_[k] = F(x_{k-1}, u_{k-1}) - x_k (gaps_[0] = 0, x_0 is given). The
  // backward pass then stores Vx_, Vxx_ for the gaps' share of the expected decrease,
  // and the forward pass keeps (1 - alpha) of each gap; a full step closes them all.
  bool feasible_ = true;
  double accepted_alpha_ = 1.0;
  double accepted_predicted_ = 0.0;
  std::vector<State> gaps_;
  std::vector<State> trial_next_;  // F(x~_k, u~_k) of the last forward pass
  std::vector<State> Vx_;
  std::vector<StateMatrix> Vxx_;
  double mu_ = 0.0, dmu_ = 1.0;
  IlqgResult<NX, NU> result_;
};

// The clone of the plant for a worker, made at its first use, when work is worth
// offering and a core is idle to take it; else null, and everything runs here.
template <int NX, int NU>
Plant<NX, NU>* IlqgSolver<NX, NU>::helper() {
  if (!offer_work_ || !options_.pool->has_idle_core()) return nullptr;
  if (!helper_) helper_ = dynamics_.clone();
  return helper_.get();
}

template <int NX, int NU>
void IlqgSolver<NX, NU>::linearize_range(Plant<NX, NU>& plant, int begin, int end) {
  for (int k = begin; k < end; ++k) {
    plant.linearize_at(k, result_.plan.states[k], result_.plan.controls[k], &A_[k], &B_[k]);
  }
}

template <int NX, int NU>
void IlqgSolver<NX, NU>::linearize_all() {
  const auto start = Clock::now();
  if (Plant<NX, NU>* other = helper()) {
    const int half = n_ / 2;
    OfferedTask second_half(*options_.pool, [this, other, half] { linearize_range(*other, half, n_); });
    linearize_range(dynamics_, 0, half);
    second_half.join();
  } else {
    linearize_range(dynamics_, 0, n_);
  }
  result_.timing.derivatives_ms += ms_since(start);
}

// Eqs. (15) to (17) with box-constrained feedforward terms. False when a free block
// of Q_uu is not positive definite (the caller raises mu and tries again).
template <int NX, int NU>
bool IlqgSolver<NX, NU>::backward_pass(ExpectedDecrease* expected) {
  const auto start = Clock::now();
  TerminalDerivatives<NX, NU> terminal;
  cost_.terminal_derivatives(result_.plan.states.back(), &terminal);
  StateMatrix Vxx = terminal.Vxx;
  State Vx = terminal.Vx;
  if (!feasible_) {
    Vx += Vxx * gaps_[n_];
    Vx_[n_] = Vx;
    Vxx_[n_] = Vxx;
  }
  *expected = {};
  bool ok = true;
  KnotDerivatives<NX, NU> l_k;
  for (int k = n_ - 1; k >= 0 && ok; --k) {
    const StateMatrix& A = A_[k];
    const ControlMatrix& B = B_[k];
    const Control& u = result_.plan.controls[k];
    cost_.running_derivatives(k, result_.plan.states[k], u, &l_k);
    StateMatrix VxxA;
    VxxA.noalias() = Vxx * A;
    ControlMatrix VxxB;
    VxxB.noalias() = Vxx * B;
    Control Qu = l_k.lu;
    Qu.noalias() += B.transpose() * Vx;
    State Qx;
    Qx.noalias() = A.transpose() * Vx;
    StateMatrix Qxx;
    Qxx.noalias() = A.transpose() * VxxA;
    ControlHessian Quu = l_k.luu;
    Quu.noalias() += B.transpose() * VxxB;
    FeedbackGain Qux;
    Qux.noalias() = B.transpose() * VxxA;
    if (l_k.state_terms) {
      Qx += l_k.lx;
      Qxx += l_k.lxx;
    }
    if (l_k.cross_terms) Qux += l_k.lux;
    // Regularised on the state side (V_xx + mu I), so the step shrinks evenly in all
    // directions: Q~uu = Quu + mu B'B, Q~ux = Qux + mu B'A (nothing to add at mu = 0,
    // where converging solves spend most passes).
    const ControlHessian Quu_reg = mu_ == 0.0 ? Quu : ControlHessian(Quu + mu_ * (B.transpose() * B));
    const FeedbackGain Qux_reg = mu_ == 0.0 ? Qux : FeedbackGain(Qux + mu_ * (B.transpose() * A));

    // A previous failed pass may have left a non-finite warm start.
    const Control warm = feedforward_[k].allFinite() ? feedforward_[k] : Control::Zero();
    const BoxQpResult<NU> qp = solve_box_qp(Quu_reg, Qu, problem_.lower - u, problem_.upper - u, warm);
    if (qp.status == BoxQpStatus::kNotPositiveDefinite) {
      ok = false;
      break;
    }
    // The clamped rows of the gains are zero: solving with the QP's factor of the
    // identity-padded free block gives exactly that from zeroed right-hand rows.
    FeedbackGain L = -Qux_reg;
    for (int j = 0; j < NU; ++j) if (!qp.free[j]) L.row(j).setZero();
    solve_with_factor<NU>(qp.factor, &L);
    const Control& l = qp.x;
    feedforward_[k] = l;
    gains_[k] = L;

    // Eqs. (16), (17) with the gains as found (clamped rows, regularised): V_x = Q_x +
    // L'(Q_uu l + Q_u) + Q_ux' l, V_xx = Q_xx + L'(Q_uu L + Q_ux) + Q_ux' L.
    const Control Quu_l = Quu * l;
    expected->d1 += l.dot(Qu);
    expected->d2 += 0.5 * l.dot(Quu_l);
    FeedbackGain M = Qux;
    M.noalias() += Quu * L;
    Vx = Qx;
    Vx.noalias() += L.transpose() * (Quu_l + Qu);
    Vx.noalias() += Qux.transpose() * l;
    Vxx = Qxx;
    Vxx.noalias() += L.transpose() * M;
    Vxx.noalias() += Qux.transpose() * L;
    Vxx = 0.5 * (Vxx + Vxx.transpose()).eval();
    if (!feasible_) {
      Vx += Vxx * gaps_[k];  // the value at the guessed x_k, seen from the rollout's
      Vx_[k] = Vx;
      Vxx_[k] = Vxx;
    }
  }
  if (ok && !feasible_) {
    expected->g1 = -expected->d1;
    expected->g2 = -2.0 * expected->d2;
    for (int k = 1; k <= n_; ++k) {
      expected->g1 -= Vx_[k].dot(gaps_[k]);
      expected->g2 += gaps_[k].dot(Vxx_[k] * gaps_[k]);
    }
  }
  result_.timing.backward_ms += ms_since(start);
  return ok;
}

// The line search's control at knot k for step alpha: eq. (18) from state x, clamped.
template <int NX, int NU>
typename IlqgSolver<NX, NU>::Control IlqgSolver<NX, NU>::trial_control(int k, double alpha, const State& x) const {
  const Trajectory<NX, NU>& plan = result_.plan;
  const Control u = plan.controls[k] + alpha * feedforward_[k] + gains_[k] * (x - plan.states[k]);
  return u.cwiseMax(problem_.lower).cwiseMin(problem_.upper);
}

template <int NX, int NU>
void IlqgSolver<NX, NU>::forward_pass(Plant<NX, NU>& plant, double alpha, std::vector<State>* states,
                                      std::vector<Control>* controls) {
  (*states)[0] = problem_.x0;
  for (int k = 0; k < n_; ++k) {
    (*controls)[k] = trial_control(k, alpha, (*states)[k]);
    const State next = plant.step_at(k, (*states)[k], (*controls)[k]);
    if (feasible_) {
      (*states)[k + 1] = next;
    } else {
      trial_next_[k + 1] = next;
      (*states)[k + 1] = next - (1.0 - alpha) * gaps_[k + 1];
    }
  }
}

// Two feasible forward passes on one plant, a knot of each in turn. Each rollout is a
// chain of dependent steps; two independent chains overlap in the core, so the pair
// takes less than twice one pass (docs/benchmarks.md). Each is the serial pass to the bit.
template <int NX, int NU>
void IlqgSolver<NX, NU>::forward_pass_pair(Plant<NX, NU>& plant, double alpha_a, double alpha_b) {
  std::vector<State>& xa = trial_states_;
  std::vector<Control>& ua = trial_controls_;
  std::vector<State>& xb = pair_states_;
  std::vector<Control>& ub = pair_controls_;
  xa[0] = problem_.x0;
  xb[0] = problem_.x0;
  for (int k = 0; k < n_; ++k) {
    ua[k] = trial_control(k, alpha_a, xa[k]);
    ub[k] = trial_control(k, alpha_b, xb[k]);
    xa[k + 1] = plant.step_at(k, xa[k], ua[k]);
    xb[k + 1] = plant.step_at(k, xb[k], ub[k]);
  }
}

// The model's decrease for a step alpha. With gaps (Mastalli et al. 2020, eq. 16 in
// our signs) it adds what closing (alpha of) them is worth to the value function.
template <int NX, int NU>
double IlqgSolver<NX, NU>::predicted_decrease(const ExpectedDecrease& expected, double alpha,
                                              const std::vector<State>& trial_states) const {
  if (feasible_) return expected.at(alpha);
  double dv = 0.0;
  for (int k = 1; k <= n_; ++k) {
    dv -= gaps_[k].dot(Vxx_[k] * (trial_states[k] - result_.plan.states[k]));
  }
  return alpha * (expected.g1 + dv) + 0.5 * alpha * alpha * (expected.g2 - 2.0 * dv);
}

// Armijo on the true cost. While gaps remain the cost of the guessed states may rise
// as they close: a rise within twice the predicted one is accepted then (Crocoddyl).
template <int NX, int NU>
bool IlqgSolver<NX, NU>::acceptable(double decrease, double predicted) const {
  if (!feasible_ && predicted < 0.0) return decrease > 2.0 * predicted;
  return decrease > 0.0 && (predicted <= 0.0 || decrease > options_.armijo * predicted);
}

// A trial's states and controls judged by the Armijo rule (acceptable). Reads only
// the solver's plan and gaps, so two trials are judged at once on two threads.
template <int NX, int NU>
Trial IlqgSolver<NX, NU>::judge(double alpha, const ExpectedDecrease& expected, const std::vector<State>& states,
                                const std::vector<Control>& controls) const {
  Trial trial;
  if (!all_finite(states)) return trial;
  trial.cost = cost_.total(states, controls);
  trial.predicted = predicted_decrease(expected, alpha, states);
  trial.accepted = acceptable(result_.cost - trial.cost, trial.predicted);
  return trial;
}

// The forward pass of step alpha on `plant` into the given buffers, judged. Touches
// no other member, so that two run at once on two plants (feasible only: FDDP's
// gapped pass also writes trial_next_).
template <int NX, int NU>
Trial IlqgSolver<NX, NU>::try_step(Plant<NX, NU>& plant, double alpha, const ExpectedDecrease& expected,
                                   std::vector<State>* states, std::vector<Control>* controls) {
  forward_pass(plant, alpha, states, controls);
  return judge(alpha, expected, *states, *controls);
}

template <int NX, int NU>
void IlqgSolver<NX, NU>::take_step(const Trial& trial, double alpha, double* new_cost) {
  *new_cost = trial.cost;
  accepted_alpha_ = alpha;
  accepted_predicted_ = trial.predicted;
}

// One round of the line search: the trial of step alpha alone, or the pair (alpha,
// r alpha) where that is cheaper. With a helper the second runs on a worker; for a
// fast plant both run here, interleaved, when `interleave` is set (a plant's step
// depends on k, x and u alone, so the order of the calls changes nothing). A pair's
// second is dropped unstarted, or not judged, when the first is accepted.
template <int NX, int NU>
Round IlqgSolver<NX, NU>::try_round(double alpha, const ExpectedDecrease& expected, bool pairable,
                                    bool interleave) {
  Round round;
  Plant<NX, NU>* other = pairable ? helper() : nullptr;
  const bool interleaved = !other && pairable && interleave && fast_plant_ && options_.interleave_trial_pairs;
  round.paired = other || interleaved;
  if (round.paired) {
    pair_states_.resize(n_ + 1);
    pair_controls_.resize(n_);
  }
  const double next = options_.line_search_ratio * alpha;
  if (other) {
    OfferedTask offered(*options_.pool, [&] {
      round.second = try_step(*other, next, expected, &pair_states_, &pair_controls_);
    });
    round.first = try_step(dynamics_, alpha, expected, &trial_states_, &trial_controls_);
    if (round.first.accepted) offered.cancel();
    else offered.join();
  } else if (interleaved) {
    forward_pass_pair(dynamics_, alpha, next);
    round.first = judge(alpha, expected, trial_states_, trial_controls_);
    if (!round.first.accepted) round.second = judge(next, expected, pair_states_, pair_controls_);
  } else {
    round.first = try_step(dynamics_, alpha, expected, &trial_states_, &trial_controls_);
  }
  return round;
}

// Backtracking on alpha: accept the first step that lowers the true cost by at least a
// fraction of what the quadratic model predicted. Never accepts a higher cost. The
// rounds judge their trials in the serial order, so the accepted step is the serial one.
template <int NX, int NU>
bool IlqgSolver<NX, NU>::line_search(const ExpectedDecrease& expected, double* new_cost) {
  const auto start = Clock::now();
  trial_states_.resize(n_ + 1);
  trial_controls_.resize(n_);
  const int steps = options_.line_search_steps;
  const double ratio = options_.line_search_ratio;
  bool accepted = false;
  double alpha = 1.0;
  for (int step = 0; step < steps; ++step, alpha *= ratio) {
    // The full step is not interleaved: converging solves mostly take it, and its pair is waste.
    const Round round = try_round(alpha, expected, feasible_ && step + 1 < steps, step > 0);
    if (round.first.accepted) {
      take_step(round.first, alpha, new_cost);
      accepted = true;
      break;
    }
    if (!round.paired) continue;
    ++step;
    alpha *= ratio;
    if (round.second.accepted) {
      trial_states_.swap(pair_states_);
      trial_controls_.swap(pair_controls_);
      take_step(round.second, alpha, new_cost);
      accepted = true;
      break;
    }
  }
  result_.timing.line_search_ms += ms_since(start);
  return accepted;
}

// The cost test's second half (IlqgOptions::cost_test_needs_full_step_model): the
// full step's predicted decrease, relative to the cost, is below the tolerance too.
template <int NX, int NU>
bool IlqgSolver<NX, NU>::model_sees_convergence(const ExpectedDecrease& expected) const {
  if (!options_.cost_test_needs_full_step_model) return true;
  return predicted_decrease(expected, 1.0, trial_states_) < options_.cost_tolerance * std::abs(result_.cost);
}

// Tassa's measure of the step's size: the largest feedforward relative to the control.
template <int NX, int NU>
double IlqgSolver<NX, NU>::feedforward_size() const {
  double sum = 0.0;
  for (int k = 0; k < n_; ++k) {
    const Control& u = result_.plan.controls[k];
    sum += (feedforward_[k].cwiseAbs().array() / (u.cwiseAbs().array() + 1.0)).maxCoeff();
  }
  return sum / n_;
}

template <int NX, int NU>
void IlqgSolver<NX, NU>::increase_mu() {
  dmu_ = std::max(dmu_ * options_.mu_factor, options_.mu_factor);
  mu_ = std::max(mu_ * dmu_, options_.mu_min);
}

template <int NX, int NU>
void IlqgSolver<NX, NU>::decrease_mu() {
  dmu_ = std::min(dmu_ / options_.mu_factor, 1.0 / options_.mu_factor);
  mu_ = mu_ * dmu_ > options_.mu_min ? mu_ * dmu_ : 0.0;
}

// The returned gains belong to a backward pass at the final trajectory, unregularised
// (mu = 0, raised only if that pass fails): the solver's mu may end large under the
// hard slack law, and gains computed with it would track little but the pressures.
template <int NX, int NU>
void IlqgSolver<NX, NU>::finish(IlqgTermination reason, bool derivatives_current) {
  result_.termination = reason;
  result_.mu = mu_;
  if (!options_.final_gains) {
    result_.plan.gains.assign(n_, FeedbackGain::Zero());
    return;
  }
  if (reason != IlqgTermination::kNonFiniteStart && reason != IlqgTermination::kCancelled) {
    if (!derivatives_current) linearize_all();
    ExpectedDecrease unused;
    mu_ = 0.0;
    dmu_ = 1.0;
    while (!backward_pass(&unused) && mu_ < options_.mu_max) increase_mu();
  }
  result_.plan.gains = gains_;
}

// The controls projected into the box; the states either their rollout or, for a
// feasibility-driven start, the guess (x_0 replaced by the problem's) with its gaps.
template <int NX, int NU>
bool IlqgSolver<NX, NU>::initialise(const std::vector<Control>& initial_controls,
                            const std::vector<State>* initial_states) {
  Trajectory<NX, NU>& plan = result_.plan;
  plan.controls.assign(n_, Control::Zero());
  for (int k = 0; k < n_ && k < static_cast<int>(initial_controls.size()); ++k) {
    plan.controls[k] = initial_controls[k].cwiseMax(problem_.lower).cwiseMin(problem_.upper);
  }
  feasible_ = initial_states == nullptr;
  if (feasible_) {
    plan.states = engine::rollout(dynamics_, problem_.x0, plan.controls);
  } else {
    plan.states = *initial_states;
    plan.states.resize(n_ + 1, problem_.x0);
    plan.states[0] = problem_.x0;
    gaps_.assign(n_ + 1, State::Zero());
    for (int k = 0; k < n_; ++k) {
      gaps_[k + 1] = dynamics_.step_at(k, plan.states[k], plan.controls[k]) - plan.states[k + 1];
    }
    trial_next_.assign(n_ + 1, State::Zero());
    Vx_.assign(n_ + 1, State::Zero());
    Vxx_.assign(n_ + 1, StateMatrix::Zero());
  }
  return all_finite(plan.states);
}

// Ends the infeasible phase: the trajectory becomes the rollout of its controls.
template <int NX, int NU>
void IlqgSolver<NX, NU>::close_gaps() {
  feasible_ = true;
  result_.plan.states = engine::rollout(dynamics_, problem_.x0, result_.plan.controls);
  result_.cost = cost_.total(result_.plan.states, result_.plan.controls);
  result_.cost_history.push_back(result_.cost);
}

template <int NX, int NU>
IlqgResult<NX, NU> IlqgSolver<NX, NU>::solve(const std::vector<Control>& initial_controls,
                             const std::vector<State>* initial_states) {
  const auto start_time = Clock::now();
  Trajectory<NX, NU>& plan = result_.plan;
  const bool finite = initialise(initial_controls, initial_states);
  result_.timing.rollout_ms = ms_since(start_time);
  fast_plant_ = result_.timing.rollout_ms < options_.pool_min_rollout_ms;
  offer_work_ = options_.pool && !fast_plant_;
  if (!finite) {
    finish(IlqgTermination::kNonFiniteStart, false);
    result_.solve_ms = ms_since(start_time);
    return std::move(result_);  // the solver is done: no copy of the plan
  }
  result_.cost = cost_.total(plan.states, plan.controls);
  result_.cost_history.push_back(result_.cost);
  mu_ = options_.mu_initial;
  bool need_derivatives = true;
  IlqgTermination reason = IlqgTermination::kMaxIterations;
  while (result_.iterations < options_.max_iterations) {
    if ((options_.cancel && options_.cancel->load(std::memory_order_relaxed)) ||
        (options_.abandon && options_.abandon->load(std::memory_order_relaxed))) {
      reason = IlqgTermination::kCancelled;
      break;
    }
    if (Clock::now() > options_.deadline) {
      reason = IlqgTermination::kTimeBudget;
      break;
    }
    if (need_derivatives) {
      linearize_all();
      need_derivatives = false;
    }
    ExpectedDecrease expected;
    if (!backward_pass(&expected)) {
      increase_mu();
      if (mu_ > options_.mu_max) { reason = IlqgTermination::kNoDescent; break; }
      continue;
    }
    ++result_.iterations;
    result_.feedforward_norm = feedforward_size();
    if (feasible_ && result_.feedforward_norm < options_.gradient_tolerance && mu_ < 1e-5) {
      reason = IlqgTermination::kGradientConverged;
      break;
    }
    double new_cost = 0.0;
    if (!line_search(expected, &new_cost)) {
      increase_mu();
      if (mu_ > options_.mu_max) { reason = IlqgTermination::kNoDescent; break; }
      continue;
    }
    const double relative = (result_.cost - new_cost) / std::max(std::abs(result_.cost), 1e-300);
    const bool was_feasible = feasible_;
    plan.states.swap(trial_states_);
    plan.controls.swap(trial_controls_);
    result_.cost = new_cost;
    result_.cost_history.push_back(new_cost);
    result_.accepted_steps.push_back({accepted_alpha_, accepted_predicted_, was_feasible});
    decrease_mu();
    need_derivatives = true;
    if (options_.on_iteration) options_.on_iteration(result_.iterations, new_cost);
    if (!was_feasible) {
      // A full step closes every gap; a partial one keeps (1 - alpha) of each.
      if (accepted_alpha_ == 1.0) feasible_ = true;
      else for (int k = 1; k <= n_; ++k) gaps_[k] = trial_next_[k] - plan.states[k];
      continue;
    }
    if (relative < options_.cost_tolerance && model_sees_convergence(expected)) {
      reason = IlqgTermination::kCostConverged;
      break;
    }
  }
  if (!feasible_) {
    close_gaps();
    need_derivatives = true;
  }
  // A_, B_ still belong to the final trajectory unless it changed since the last pass.
  finish(reason, !need_derivatives);
  result_.solve_ms = ms_since(start_time);
  return std::move(result_);
}

}  // namespace ilqg_detail

template <int NX, int NU>
std::vector<typename Dims<NX, NU>::State> rollout(Plant<NX, NU>& dynamics,
                                                  const typename Dims<NX, NU>::State& x0,
                                                  const std::vector<typename Dims<NX, NU>::Control>& controls) {
  std::vector<typename Dims<NX, NU>::State> states(controls.size() + 1);
  states[0] = x0;
  for (size_t k = 0; k < controls.size(); ++k) {
    states[k + 1] = dynamics.step_at(static_cast<int>(k), states[k], controls[k]);
  }
  return states;
}

template <int NX, int NU>
IlqgResult<NX, NU> solve_ilqg(Plant<NX, NU>& dynamics, const Problem<NX, NU>& problem,
                              const std::vector<typename Dims<NX, NU>::Control>& initial_controls,
                              const IlqgOptions& options, IlqgWorkspace<NX, NU>* workspace) {
  return ilqg_detail::IlqgSolver<NX, NU>(dynamics, problem, options, workspace).solve(initial_controls, nullptr);
}

template <int NX, int NU>
IlqgResult<NX, NU> solve_fddp(Plant<NX, NU>& dynamics, const Problem<NX, NU>& problem,
                              const std::vector<typename Dims<NX, NU>::State>& initial_states,
                              const std::vector<typename Dims<NX, NU>::Control>& initial_controls,
                              const IlqgOptions& options) {
  return ilqg_detail::IlqgSolver<NX, NU>(dynamics, problem, options).solve(initial_controls, &initial_states);
}

// Instantiates the solver for one plant's dimensions (in that plant's adapter .cpp).
#define HAS_ENGINE_INSTANTIATE_ILQG(NX, NU)                                                        \
  template IlqgResult<NX, NU> solve_ilqg<NX, NU>(Plant<NX, NU>&, const Problem<NX, NU>&,           \
                                                 const std::vector<Dims<NX, NU>::Control>&,         \
                                                 const IlqgOptions&, IlqgWorkspace<NX, NU>*);       \
  template IlqgResult<NX, NU> solve_fddp<NX, NU>(Plant<NX, NU>&, const Problem<NX, NU>&,           \
                                                 const std::vector<Dims<NX, NU>::State>&,           \
                                                 const std::vector<Dims<NX, NU>::Control>&,         \
                                                 const IlqgOptions&);                               \
  template std::vector<Dims<NX, NU>::State> rollout<NX, NU>(                                        \
      Plant<NX, NU>&, const Dims<NX, NU>::State&, const std::vector<Dims<NX, NU>::Control>&)

}  // namespace has::engine
