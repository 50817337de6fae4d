// State inequality constraints for ILQG by an augmented Lagrangian (Powell-Hestenes-
// Rockafellar, as in Howell, Jackson and Manchester's ALTRO, 2019): linear rows
// a' x_k >= b on the states of the running knots, priced into the running cost by
//   psi(c) = (max(0, lambda - rho c)^2 - lambda^2) / (2 rho),   c = a' x_k - b,
// which is C1 with psi' = -max(0, lambda - rho c) and psi'' = rho where the row is
// pressed (lambda - rho c > 0), zero elsewhere. ILQG minimises the priced problem; the
// outer loop updates lambda <- max(0, lambda - rho c) and raises rho while the largest
// violation does not shrink, until it is below a tolerance and the inner solve converged.
//
// Why linear rows only: that is what a plant held in one mode per knot needs (a
// string margin of the ankle is linear in the state), and their psi'' is exact
// (rho a a'), so the backward pass sees the constraint's true curvature.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/cost.h"
#include "engine/ilqg.h"

namespace has::engine {

template <int NX>
struct LinearStateRow {
  Eigen::Matrix<double, NX, 1> a;  // a' x_k >= b
  double b = 0.0;
  int knot = 0;                    // 0 < knot < horizon (x_0 is given, x_N has no running cost)
};

// The rows with their multipliers and the penalty, priced onto a base cost. The rows
// are grouped by knot (first_row_ indexes them), so a knot's terms cost one lookup.
template <int NX, int NU>
class AugmentedLagrangianCost final : public Cost<NX, NU> {
 public:
  using State = typename Dims<NX, NU>::State;
  using Control = typename Dims<NX, NU>::Control;

  // `rows` in any order, each at a knot in [0, horizon). The base cost must outlive
  // this one.
  AugmentedLagrangianCost(const Cost<NX, NU>& base, std::vector<LinearStateRow<NX>> rows, int horizon)
      : base_(base), rows_(std::move(rows)), first_row_(horizon + 1, 0), lambda_(rows_.size(), 0.0) {
    std::stable_sort(rows_.begin(), rows_.end(),
                     [](const LinearStateRow<NX>& p, const LinearStateRow<NX>& q) { return p.knot < q.knot; });
    for (const LinearStateRow<NX>& row : rows_) {
      if (row.knot < 0 || row.knot >= horizon) {
        throw std::invalid_argument("AugmentedLagrangianCost: a row's knot is outside [0, horizon)");
      }
      ++first_row_[row.knot + 1];
    }
    for (int k = 0; k < horizon; ++k) first_row_[k + 1] += first_row_[k];
  }

  const std::vector<LinearStateRow<NX>>& rows() const { return rows_; }
  const std::vector<double>& multipliers() const { return lambda_; }
  double penalty() const { return rho_; }
  void set_penalty(double rho) { rho_ = rho; }

  double row_value(std::size_t i, const State& x) const { return rows_[i].a.dot(x) - rows_[i].b; }

  // The largest violation max(0, -c) over the rows along `states` (N + 1 states).
  double violation(const std::vector<State>& states) const {
    double worst = 0.0;
    for (std::size_t i = 0; i < rows_.size(); ++i) worst = std::max(worst, -row_value(i, states[rows_[i].knot]));
    return worst;
  }

  // The first-order multiplier update at `states`.
  void update_multipliers(const std::vector<State>& states) {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      lambda_[i] = std::max(0.0, lambda_[i] - rho_ * row_value(i, states[rows_[i].knot]));
    }
  }

  // The constraints' share of the cost at knot k.
  double priced(int k, const State& x) const {
    double v = 0.0;
    for (int i = first_row_[k]; i < first_row_[k + 1]; ++i) {
      const double pressed = std::max(0.0, lambda_[i] - rho_ * row_value(i, x));
      v += (pressed * pressed - lambda_[i] * lambda_[i]) / (2.0 * rho_);
    }
    return v;
  }

  double running(int k, const State& x, const Control& u) const override {
    return base_.running(k, x, u) + priced(k, x);
  }

  void running_derivatives(int k, const State& x, const Control& u,
                           KnotDerivatives<NX, NU>* d) const override {
    base_.running_derivatives(k, x, u, d);
    for (int i = first_row_[k]; i < first_row_[k + 1]; ++i) {
      const double pressed = lambda_[i] - rho_ * row_value(i, x);
      if (pressed <= 0.0) continue;  // psi is flat here: no terms
      if (!d->state_terms) {
        d->state_terms = true;
        d->lx.setZero();
        d->lxx.setZero();
      }
      d->lx -= pressed * rows_[i].a;
      d->lxx += rho_ * rows_[i].a * rows_[i].a.transpose();
    }
  }

  double terminal(const State& x) const override { return base_.terminal(x); }
  void terminal_derivatives(const State& x, TerminalDerivatives<NX, NU>* d) const override {
    base_.terminal_derivatives(x, d);
  }

  double total(const std::vector<State>& states, const std::vector<Control>& controls) const override {
    double v = base_.total(states, controls);
    for (int k = 0; k + 1 < static_cast<int>(first_row_.size()); ++k) {
      if (first_row_[k + 1] > first_row_[k]) v += priced(k, states[k]);
    }
    return v;
  }

 private:
  const Cost<NX, NU>& base_;
  std::vector<LinearStateRow<NX>> rows_;
  std::vector<int> first_row_;  // rows of knot k: [first_row_[k], first_row_[k + 1])
  std::vector<double> lambda_;
  double rho_ = 1.0;
};

struct AugmentedLagrangianOptions {
  double rho_initial = 1e3;
  double rho_factor = 10.0;
  double rho_max = 1e10;
  // Stop when no row is violated by more than this (in the rows' own units).
  double violation_tolerance = 1e-8;
  // rho rises when an outer iteration did not cut the violation by this factor.
  double violation_progress = 0.25;
  int max_outer_iterations = 12;
  // A feasible iterate whose inner solve hit its cap is solved on while its base cost
  // falls by more than this (relative) from the last such iterate.
  double feasible_gain = 1e-4;
  IlqgOptions ilqg;  // each inner solve
};

template <int NX, int NU>
struct AugmentedLagrangianResult {
  IlqgResult<NX, NU> solve;      // the last inner solve (its cost includes the pricing)
  double base_cost = 0.0;        // the base cost of solve.plan
  double violation = 0.0;        // the largest violation along solve.plan
  std::vector<double> multipliers;  // per row, in the order of rows()
  std::vector<LinearStateRow<NX>> rows;
  int outer_iterations = 0;
  int inner_iterations = 0;      // ILQG iterations over every inner solve
  bool converged = false;        // violation within the tolerance and the last inner solve converged
};

// Minimises problem.cost subject to the rows by the outer loop above, each inner solve
// warm-started from the last. The plant may vary with the knot (Plant::step_at).
template <int NX, int NU>
AugmentedLagrangianResult<NX, NU> solve_augmented_lagrangian(
    Plant<NX, NU>& plant, const Problem<NX, NU>& problem, std::vector<LinearStateRow<NX>> rows,
    const std::vector<typename Dims<NX, NU>::Control>& initial_controls,
    const AugmentedLagrangianOptions& options = {}) {
  AugmentedLagrangianCost<NX, NU> priced(*problem.cost, std::move(rows), problem.horizon);
  priced.set_penalty(options.rho_initial);
  Problem<NX, NU> inner = problem;
  inner.cost = &priced;
  AugmentedLagrangianResult<NX, NU> out;
  std::vector<typename Dims<NX, NU>::Control> controls = initial_controls;
  double last_violation = INFINITY;
  double last_feasible = INFINITY;  // base cost of the last feasible, capped iterate
  for (int outer = 0; outer < options.max_outer_iterations; ++outer) {
    out.solve = solve_ilqg(plant, inner, controls, options.ilqg);
    ++out.outer_iterations;
    out.inner_iterations += out.solve.iterations;
    if (out.solve.termination == IlqgTermination::kNonFiniteStart ||
        out.solve.termination == IlqgTermination::kCancelled ||
        out.solve.termination == IlqgTermination::kTimeBudget) {
      break;
    }
    controls = out.solve.plan.controls;
    out.violation = priced.violation(out.solve.plan.states);
    priced.update_multipliers(out.solve.plan.states);
    if (out.violation <= options.violation_tolerance) {
      // Feasible is not optimal: an inner solve stopped by its iteration cap goes on
      // from its plan in the next outer iteration (a plan started feasible would
      // otherwise end wherever the cap left it).
      if (is_converged(out.solve.termination)) {
        out.converged = true;
        break;
      }
      // ... but only while that pays: a feasible iterate that gains less than
      // feasible_gain on the last one ends the loop (unconverged).
      const double base = problem.cost->total(out.solve.plan.states, out.solve.plan.controls);
      if (last_feasible - base <= options.feasible_gain * std::abs(base)) break;
      last_feasible = base;
      continue;
    }
    if (out.violation > options.violation_progress * last_violation) {
      priced.set_penalty(std::min(options.rho_max, priced.penalty() * options.rho_factor));
    }
    last_violation = out.violation;
  }
  out.violation = priced.violation(out.solve.plan.states);
  out.base_cost = problem.cost->total(out.solve.plan.states, out.solve.plan.controls);
  out.multipliers = priced.multipliers();
  out.rows = priced.rows();
  return out;
}

}  // namespace has::engine
