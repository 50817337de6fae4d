#include "engine/ilqg.h"

#include <chrono>
#include <cmath>

#include <Eigen/LU>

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
struct ExpectedDecrease {
  double d1 = 0.0, d2 = 0.0;
  double at(double alpha) const { return -(alpha * d1 + alpha * alpha * d2); }
};

class IlqgSolver {
 public:
  IlqgSolver(DynamicsModel& dynamics, const OptimalControlProblem& problem,
             const IlqgOptions& options)
      : dynamics_(dynamics), problem_(problem), options_(options),
        box_(problem.effective_bounds()), n_(problem.horizon),
        A_(n_), B_(n_), feedforward_(n_, Control::Zero()), gains_(n_, FeedbackGain::Zero()) {}

  IlqgResult solve(const std::vector<Control>& initial_controls);

 private:
  bool backward_pass(ExpectedDecrease* expected);
  void linearize_all();
  bool line_search(const ExpectedDecrease& expected, double* new_cost);
  void forward_pass(double alpha, std::vector<State>* states, std::vector<Control>* controls);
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
  State Vx = cost.terminal_gradient(result_.plan.states.back());
  StateMatrix Vxx = cost.terminal_hessian().asDiagonal();
  *expected = {};
  bool ok = true;
  for (int k = n_ - 1; k >= 0 && ok; --k) {
    const StateMatrix& A = A_[k];
    const ControlMatrix& B = B_[k];
    const Control& u = result_.plan.controls[k];
    const Eigen::Matrix<double, kControlDim, kStateDim> BtV = B.transpose() * Vxx;
    const Control Qu = cost.running_gradient(u) + B.transpose() * Vx;
    const State Qx = A.transpose() * Vx;
    const StateMatrix Qxx = A.transpose() * Vxx * A;
    const ControlHessian Quu = ControlHessian(cost.running_hessian().asDiagonal()) + BtV * B;
    const FeedbackGain Qux = BtV * A;
    // Regularised on the state side (V_xx + mu I), so the step shrinks evenly in all
    // directions: Q~uu = Quu + mu B'B, Q~ux = Qux + mu B'A.
    const ControlHessian Quu_reg = Quu + mu_ * (B.transpose() * B);
    const FeedbackGain Qux_reg = Qux + mu_ * (B.transpose() * A);

    // A previous failed pass may have left a non-finite warm start.
    const Control warm = feedforward_[k].allFinite() ? feedforward_[k] : Control::Zero();
    const BoxQpResult qp = solve_box_qp(Quu_reg, Qu, box_.lower - u, box_.upper - u, warm);
    // The QP can stop on a zero gradient before it factors (a zero weight on a control
    // with no effect yet): check the free block here, not only inside the QP.
    const ControlHessian free_block = restrict_to_free(Quu_reg, qp.free);
    if (qp.status == BoxQpStatus::kNotPositiveDefinite ||
        Eigen::LLT<ControlHessian>(free_block).info() != Eigen::Success) {
      ok = false;
      break;
    }
    FeedbackGain L = -free_block.inverse() * Qux_reg;
    for (int j = 0; j < kControlDim; ++j) if (!qp.free[j]) L.row(j).setZero();
    const Control& l = qp.x;
    feedforward_[k] = l;
    gains_[k] = L;

    expected->d1 += l.dot(Qu);
    expected->d2 += 0.5 * l.dot(Quu * l);
    Vx = Qx + L.transpose() * Quu * l + L.transpose() * Qu + Qux.transpose() * l;
    Vxx = Qxx + L.transpose() * Quu * L + L.transpose() * Qux + Qux.transpose() * L;
    Vxx = 0.5 * (Vxx + Vxx.transpose()).eval();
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
    (*states)[k + 1] = dynamics_.step((*states)[k], (*controls)[k]);
  }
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
    const double decrease = result_.cost - cost;
    const double predicted = expected.at(alpha);
    accepted = decrease > 0.0 && (predicted <= 0.0 || decrease > options_.armijo * predicted);
    if (accepted) *new_cost = cost;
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

IlqgResult IlqgSolver::solve(const std::vector<Control>& initial_controls) {
  const auto start = Clock::now();
  Trajectory& plan = result_.plan;
  plan.controls.resize(n_, Control::Zero());
  for (int k = 0; k < n_ && k < static_cast<int>(initial_controls.size()); ++k) {
    plan.controls[k] = initial_controls[k].cwiseMax(box_.lower).cwiseMin(box_.upper);
  }
  plan.states = rollout(dynamics_, problem_.x0, plan.controls);
  result_.timing.rollout_ms = ms_since(start);
  if (!all_finite(plan.states)) {
    finish(IlqgTermination::kNonFiniteStart, false);
    result_.solve_ms = ms_since(start);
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
    if (result_.feedforward_norm < options_.gradient_tolerance && mu_ < 1e-5) {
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
    plan.states.swap(trial_states_);
    plan.controls.swap(trial_controls_);
    result_.cost = new_cost;
    result_.cost_history.push_back(new_cost);
    decrease_mu();
    need_derivatives = true;
    if (relative < options_.cost_tolerance) { reason = IlqgTermination::kCostConverged; break; }
  }
  // A_, B_ still belong to the final trajectory unless it changed since the last pass.
  finish(reason, !need_derivatives);
  result_.solve_ms = ms_since(start);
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
  return IlqgSolver(dynamics, problem, options).solve(initial_controls);
}

}  // namespace has
