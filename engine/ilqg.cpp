#include "engine/ilqg.h"

#include <chrono>
#include <cmath>

#include "engine/box_qp.h"

namespace has {
namespace {

using Clock = std::chrono::steady_clock;


double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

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

class IlqgSolver {
 public:
  IlqgSolver(DynamicsModel& dynamics, const OptimalControlProblem& problem,
             const IlqgOptions& options)
      : dynamics_(dynamics), problem_(problem), options_(options),
        box_(problem.effective_bounds()), n_(problem.horizon),
        A_(n_), B_(n_), feedforward_(n_, Control::Zero()), gains_(n_, FeedbackGain::Zero()) {}

  IlqgResult solve(const std::vector<Control>& initial_controls,
                   const std::vector<State>* initial_states);

 private:
  bool initialise(const std::vector<Control>& initial_controls, const std::vector<State>* initial_states);
  bool backward_pass(ExpectedDecrease* expected);
  void linearize_all();
  bool line_search(const ExpectedDecrease& expected, double* new_cost);
  void forward_pass(double alpha, std::vector<State>* states, std::vector<Control>* controls);
  double predicted_decrease(const ExpectedDecrease& expected, double alpha) const;
  bool acceptable(double decrease, double predicted) const;
  void close_gaps();
  double feedforward_size() const;
  void increase_mu();
  void decrease_mu();
  void finish(IlqgTermination reason, bool derivatives_current);

  DynamicsModel& dynamics_;
  const OptimalControlProblem& problem_;
  const IlqgOptions& options_;
  const ControlBounds box_;
  const int n_;
  std::vector<StateMatrix> A_;
  std::vector<ControlMatrix> B_;
  std::vector<Control> feedforward_;
  std::vector<FeedbackGain> gains_;
  std::vector<State> trial_states_;
  std::vector<Control> trial_controls_;
  // Feasibility-driven DDP (Mastalli et al. 2020): while the states are a guess, not a
  // rollout, gaps_[k] = F(x_{k-1}, u_{k-1}) - x_k (gaps_[0] = 0, x_0 is given). The
  // backward pass then stores Vx_, Vxx_ for the gaps' share of the expected decrease,
  // and the forward pass keeps (1 - alpha) of each gap; a full step closes them all.
  bool feasible_ = true;
  double accepted_alpha_ = 1.0;
  std::vector<State> gaps_;
  std::vector<State> trial_next_;  // F(x~_k, u~_k) of the last forward pass
  std::vector<State> Vx_;
  std::vector<StateMatrix> Vxx_;
  double mu_ = 0.0, dmu_ = 1.0;
  IlqgResult result_;
};

void IlqgSolver::linearize_all() {
  const auto start = Clock::now();
  for (int k = 0; k < n_; ++k) {
    dynamics_.linearize(result_.plan.states[k], result_.plan.controls[k], &A_[k], &B_[k]);
  }
  result_.timing.derivatives_ms += ms_since(start);
}

// Eqs. (15) to (17) with box-constrained feedforward terms. False when a free block
// of Q_uu is not positive definite (the caller raises mu and tries again).
bool IlqgSolver::backward_pass(ExpectedDecrease* expected) {
  const auto start = Clock::now();
  const QuadraticCost& cost = problem_.cost;
  StateMatrix Vxx = cost.terminal_hessian().asDiagonal();
  State Vx = cost.terminal_gradient(result_.plan.states.back());
  if (!feasible_) {
    Vx += Vxx * gaps_[n_];
    Vx_[n_] = Vx;
    Vxx_[n_] = Vxx;
  }
  *expected = {};
  bool ok = true;
  for (int k = n_ - 1; k >= 0 && ok; --k) {
    const StateMatrix& A = A_[k];
    const ControlMatrix& B = B_[k];
    const Control& u = result_.plan.controls[k];
    const StateMatrix VxxA = Vxx * A;
    const ControlMatrix VxxB = Vxx * B;
    const Control Qu = cost.running_gradient(u) + B.transpose() * Vx;
    const State Qx = A.transpose() * Vx;
    const StateMatrix Qxx = A.transpose() * VxxA;
    const ControlHessian Quu = ControlHessian(cost.running_hessian().asDiagonal()) + B.transpose() * VxxB;
    const FeedbackGain Qux = B.transpose() * VxxA;
    // Regularised on the state side (V_xx + mu I), so the step shrinks evenly in all
    // directions: Q~uu = Quu + mu B'B, Q~ux = Qux + mu B'A.
    const ControlHessian Quu_reg = Quu + mu_ * (B.transpose() * B);
    const FeedbackGain Qux_reg = Qux + mu_ * (B.transpose() * A);

    // A previous failed pass may have left a non-finite warm start.
    const Control warm = feedforward_[k].allFinite() ? feedforward_[k] : Control::Zero();
    const BoxQpResult qp = solve_box_qp(Quu_reg, Qu, box_.lower - u, box_.upper - u, warm);
    if (qp.status == BoxQpStatus::kNotPositiveDefinite) {
      ok = false;
      break;
    }
    // The clamped rows of the gains are zero: solving with the QP's factor of the
    // identity-padded free block gives exactly that from zeroed right-hand rows.
    // Column by column: Eigen's matrix right-hand side takes its blocked path here.
    FeedbackGain L;
    for (int c = 0; c < kStateDim; ++c) {
      Control column = Qux_reg.col(c);
      for (int j = 0; j < kControlDim; ++j) if (!qp.free[j]) column[j] = 0.0;
      L.col(c) = -qp.factor.solve(column);
    }
    const Control& l = qp.x;
    feedforward_[k] = l;
    gains_[k] = L;

    expected->d1 += l.dot(Qu);
    expected->d2 += 0.5 * l.dot(Quu * l);
    const Eigen::Matrix<double, kStateDim, kControlDim> LtQuu = L.transpose() * Quu;
    Vx = Qx + LtQuu * l + L.transpose() * Qu + Qux.transpose() * l;
    Vxx = Qxx + LtQuu * L + L.transpose() * Qux + Qux.transpose() * L;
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

void IlqgSolver::forward_pass(double alpha, std::vector<State>* states,
                              std::vector<Control>* controls) {
  const Trajectory& plan = result_.plan;
  (*states)[0] = problem_.x0;
  for (int k = 0; k < n_; ++k) {
    const Control u = plan.controls[k] + alpha * feedforward_[k] +
                      gains_[k] * ((*states)[k] - plan.states[k]);
    (*controls)[k] = u.cwiseMax(box_.lower).cwiseMin(box_.upper);
    const State next = dynamics_.step((*states)[k], (*controls)[k]);
    if (feasible_) {
      (*states)[k + 1] = next;
    } else {
      trial_next_[k + 1] = next;
      (*states)[k + 1] = next - (1.0 - alpha) * gaps_[k + 1];
    }
  }
}

// The model's decrease for a step alpha. With gaps (Mastalli et al. 2020, eq. 16 in
// our signs) it adds what closing (alpha of) them is worth to the value function.
double IlqgSolver::predicted_decrease(const ExpectedDecrease& expected, double alpha) const {
  if (feasible_) return expected.at(alpha);
  double dv = 0.0;
  for (int k = 1; k <= n_; ++k) {
    dv -= gaps_[k].dot(Vxx_[k] * (trial_states_[k] - result_.plan.states[k]));
  }
  return alpha * (expected.g1 + dv) + 0.5 * alpha * alpha * (expected.g2 - 2.0 * dv);
}

// Armijo on the true cost. While gaps remain the cost of the guessed states may rise
// as they close: a rise within twice the predicted one is accepted then (Crocoddyl).
bool IlqgSolver::acceptable(double decrease, double predicted) const {
  if (!feasible_ && predicted < 0.0) return decrease > 2.0 * predicted;
  return decrease > 0.0 && (predicted <= 0.0 || decrease > options_.armijo * predicted);
}

// Backtracking on alpha: accept the first step that lowers the true cost by at least a
// fraction of what the quadratic model predicted. Never accepts a higher cost.
bool IlqgSolver::line_search(const ExpectedDecrease& expected, double* new_cost) {
  const auto start = Clock::now();
  trial_states_.resize(n_ + 1);
  trial_controls_.resize(n_);
  bool accepted = false;
  double alpha = 1.0;
  for (int step = 0; step < options_.line_search_steps && !accepted; ++step, alpha *= 0.5) {
    forward_pass(alpha, &trial_states_, &trial_controls_);
    if (!all_finite(trial_states_)) continue;
    const double cost = problem_.cost.total(trial_states_, trial_controls_);
    accepted = acceptable(result_.cost - cost, predicted_decrease(expected, alpha));
    if (accepted) {
      *new_cost = cost;
      accepted_alpha_ = alpha;
    }
  }
  result_.timing.line_search_ms += ms_since(start);
  return accepted;
}

// Tassa's measure of the step's size: the largest feedforward relative to the control.
double IlqgSolver::feedforward_size() const {
  double sum = 0.0;
  for (int k = 0; k < n_; ++k) {
    const Control& u = result_.plan.controls[k];
    sum += (feedforward_[k].cwiseAbs().array() / (u.cwiseAbs().array() + 1.0)).maxCoeff();
  }
  return sum / n_;
}

void IlqgSolver::increase_mu() {
  dmu_ = std::max(dmu_ * options_.mu_factor, options_.mu_factor);
  mu_ = std::max(mu_ * dmu_, options_.mu_min);
}

void IlqgSolver::decrease_mu() {
  dmu_ = std::min(dmu_ / options_.mu_factor, 1.0 / options_.mu_factor);
  mu_ = mu_ * dmu_ > options_.mu_min ? mu_ * dmu_ : 0.0;
}

// The returned gains belong to a backward pass at the final trajectory, unregularised
// (mu = 0, raised only if that pass fails): the solver's mu may end large under the
// hard slack law, and gains computed with it would track little but the pressures.
void IlqgSolver::finish(IlqgTermination reason, bool derivatives_current) {
  result_.termination = reason;
  result_.mu = mu_;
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
bool IlqgSolver::initialise(const std::vector<Control>& initial_controls,
                            const std::vector<State>* initial_states) {
  Trajectory& plan = result_.plan;
  plan.controls.assign(n_, Control::Zero());
  for (int k = 0; k < n_ && k < static_cast<int>(initial_controls.size()); ++k) {
    plan.controls[k] = initial_controls[k].cwiseMax(box_.lower).cwiseMin(box_.upper);
  }
  feasible_ = initial_states == nullptr;
  if (feasible_) {
    plan.states = rollout(dynamics_, problem_.x0, plan.controls);
  } else {
    plan.states = *initial_states;
    plan.states.resize(n_ + 1, problem_.x0);
    plan.states[0] = problem_.x0;
    gaps_.assign(n_ + 1, State::Zero());
    for (int k = 0; k < n_; ++k) {
      gaps_[k + 1] = dynamics_.step(plan.states[k], plan.controls[k]) - plan.states[k + 1];
    }
    trial_next_.assign(n_ + 1, State::Zero());
    Vx_.assign(n_ + 1, State::Zero());
    Vxx_.assign(n_ + 1, StateMatrix::Zero());
  }
  return all_finite(plan.states);
}

// Ends the infeasible phase: the trajectory becomes the rollout of its controls.
void IlqgSolver::close_gaps() {
  feasible_ = true;
  result_.plan.states = rollout(dynamics_, problem_.x0, result_.plan.controls);
  result_.cost = problem_.cost.total(result_.plan.states, result_.plan.controls);
  result_.cost_history.push_back(result_.cost);
}

IlqgResult IlqgSolver::solve(const std::vector<Control>& initial_controls,
                             const std::vector<State>* initial_states) {
  const auto start_time = Clock::now();
  Trajectory& plan = result_.plan;
  const bool finite = initialise(initial_controls, initial_states);
  result_.timing.rollout_ms = ms_since(start_time);
  if (!finite) {
    finish(IlqgTermination::kNonFiniteStart, false);
    result_.solve_ms = ms_since(start_time);
    return result_;
  }
  result_.cost = problem_.cost.total(plan.states, plan.controls);
  result_.cost_history.push_back(result_.cost);
  mu_ = options_.mu_initial;
  bool need_derivatives = true;
  IlqgTermination reason = IlqgTermination::kMaxIterations;
  while (result_.iterations < options_.max_iterations) {
    if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) {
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
    decrease_mu();
    need_derivatives = true;
    if (options_.on_iteration) options_.on_iteration(result_.iterations, new_cost);
    if (!was_feasible) {
      // A full step closes every gap; a partial one keeps (1 - alpha) of each.
      if (accepted_alpha_ == 1.0) feasible_ = true;
      else for (int k = 1; k <= n_; ++k) gaps_[k] = trial_next_[k] - plan.states[k];
      continue;
    }
    if (relative < options_.cost_tolerance) { reason = IlqgTermination::kCostConverged; break; }
  }
  if (!feasible_) {
    close_gaps();
    need_derivatives = true;
  }
  // A_, B_ still belong to the final trajectory unless it changed since the last pass.
  finish(reason, !need_derivatives);
  result_.solve_ms = ms_since(start_time);
  return result_;
}

}  // namespace

std::string_view to_string(IlqgTermination reason) {
  switch (reason) {
    case IlqgTermination::kCostConverged: return "cost converged";
    case IlqgTermination::kGradientConverged: return "gradient converged";
    case IlqgTermination::kNoDescent: return "no descent direction (local minimum)";
    case IlqgTermination::kMaxIterations: return "iteration limit";
    case IlqgTermination::kCancelled: return "cancelled";
    case IlqgTermination::kNonFiniteStart: return "initial rollout not finite";
    case IlqgTermination::kTimeBudget: return "time budget reached";
  }
  return "unknown";
}

bool is_converged(IlqgTermination reason) {
  return reason == IlqgTermination::kCostConverged ||
         reason == IlqgTermination::kGradientConverged || reason == IlqgTermination::kNoDescent;
}

std::vector<State> rollout(DynamicsModel& dynamics, const State& x0,
                           const std::vector<Control>& controls) {
  std::vector<State> states(controls.size() + 1);
  states[0] = x0;
  for (size_t k = 0; k < controls.size(); ++k) states[k + 1] = dynamics.step(states[k], controls[k]);
  return states;
}

IlqgResult solve_ilqg(DynamicsModel& dynamics, const OptimalControlProblem& problem,
                      const std::vector<Control>& initial_controls, const IlqgOptions& options) {
  return IlqgSolver(dynamics, problem, options).solve(initial_controls, nullptr);
}

IlqgResult solve_fddp(DynamicsModel& dynamics, const OptimalControlProblem& problem,
                      const std::vector<State>& initial_states,
                      const std::vector<Control>& initial_controls, const IlqgOptions& options) {
  return IlqgSolver(dynamics, problem, options).solve(initial_controls, &initial_states);
}

}  // namespace has
