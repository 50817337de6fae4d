// The planner's mode-schedule polish (ankle/schedule_polish.h) and its pieces: the
// plant held in one mode per knot (ankle/scheduled_dynamics.h), the augmented
// Lagrangian's pricing of the mode rows (engine/augmented_lagrangian.h), and the
// polish itself on the paper's problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "ankle/best_optimum.h"
#include "ankle/polish_paths.h"
#include "ankle/schedule_polish.h"
#include "paper_problem.h"

namespace has {
namespace {

using test::kCase1;
using test::kCase2;

// States around the paper's trajectories: angles within +-1.2 rad, pressures 0 to 1.
State random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-1.2, 1.2), speed(-2.0, 2.0), pressure(0.0, 1.0), current(-1.0, 1.0);
  return State(angle(rng), speed(rng), pressure(rng), pressure(rng), current(rng));
}

Control random_control(std::mt19937& rng) {
  std::uniform_real_distribution<double> valve(0.0, 1.0), motor(-1.0, 1.0);
  return Control(valve(rng), valve(rng), motor(rng));
}

// Held in the hard law's own mode at x, the scheduled plant is the hard law: the same
// step and the same Jacobians (both have a zero flag derivative off the switch). The
// same arithmetic on the same flags, so they agree to rounding (1e-13 on O(1) values);
// a plant that ignored its schedule, or read another knot's row, would be off by a
// string's force times dt (O(0.1)) at the knots where the two modes differ.
TEST(ScheduledDynamics, EqualsTheHardLawInItsOwnModeAndDiffersInTheOther) {
  const PlantParameters p = test::nominal_parameters();
  AnalyticDynamics hard = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  std::mt19937 rng(11);
  int compared = 0, differing = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const State x = random_state(rng);
    const Control u = random_control(rng);
    const std::array<double, 2> margins = string_margins(p, x);
    if (std::abs(margins[0]) < 1e-3 || std::abs(margins[1]) < 1e-3) continue;
    const std::array<bool, 2> own = {margins[0] >= 0.0, margins[1] >= 0.0};
    // Knot 3 in x's own mode, knot 4 with muscle 1's string in the other.
    TautSchedule schedule(6, std::array<bool, 2>{false, false});
    schedule[3] = own;
    schedule[4] = {!own[0], own[1]};
    ScheduledDynamics scheduled(p, DiscreteScheme::kExplicitEuler, test::kDt, schedule);
    StateMatrix A_hard, A_own;
    ControlMatrix B_hard, B_own;
    hard.linearize(x, u, &A_hard, &B_hard);
    scheduled.linearize_at(3, x, u, &A_own, &B_own);
    EXPECT_LT((scheduled.step_at(3, x, u) - hard.step(x, u)).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((A_own - A_hard).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((B_own - B_hard).cwiseAbs().maxCoeff(), 1e-13);
    // The string of muscle 1 pulls with force F1 (tens of N at these pressures): its
    // flag flipped moves omega by dt r F1 / I, far above rounding.
    const double omega_change = std::abs(scheduled.step_at(4, x, u)[kOmega] - hard.step(x, u)[kOmega]);
    if (omega_change > 1e-6) ++differing;
    ++compared;
  }
  EXPECT_GT(compared, 50);
  // Muscle 1's curve is zero only at P1 = 0 (and P1 = 2 / keps, out of range).
  EXPECT_EQ(differing, compared);
}

TEST(ScheduledDynamics, RefusesAKnotPastItsSchedule) {
  ScheduledDynamics scheduled(test::nominal_parameters(), DiscreteScheme::kExplicitEuler, test::kDt,
                              TautSchedule(3, std::array<bool, 2>{true, true}));
  EXPECT_THROW(scheduled.step_at(3, State::Zero(), Control::Zero()), std::out_of_range);
  EXPECT_THROW(scheduled.step_at(-1, State::Zero(), Control::Zero()), std::out_of_range);
}

// The rows are the margins' gradients: a row's value a'x - b is the margin (taut) or
// minus it (slack) less delta, to rounding.
TEST(ScheduleRows, AreTheStringMarginsOnTheModesSide) {
  const PlantParameters p = test::nominal_parameters();
  const TautSchedule schedule = {{true, false}, {true, false}, {false, true}};
  const auto rows = schedule_rows(p, schedule, 1e-6);
  ASSERT_EQ(rows.size(), 4u);  // knots 1 and 2, two muscles each; knot 0 is x0's own
  std::mt19937 rng(5);
  const State x = random_state(rng);
  for (const auto& row : rows) {
    const int m = static_cast<int>(&row - rows.data()) % 2;
    const double sign = schedule[static_cast<std::size_t>(row.knot)][m] ? 1.0 : -1.0;
    EXPECT_NEAR(row.a.dot(x) - row.b, sign * string_margins(p, x)[m] - 1e-6, 1e-14);
  }
}

// psi's gradient and Hessian against central differences of running() at points away
// from the kink (lambda - rho c = 0), where psi is a quadratic: the differences are
// then exact up to rounding, about eps * |psi| / h^2 = 1e-16 * 1e3 / 1e-8 for the
// Hessian's second differences at h = 1e-4; the tolerance is 1e-5 relative to rho.
TEST(AugmentedLagrangianCost, DerivativesMatchFiniteDifferences) {
  const QuadraticCost base = test::paper_problem(kCase1, ActuatorSet::kHybrid).cost;
  std::mt19937 rng(3);
  std::vector<engine::LinearStateRow<kStateDim>> rows;
  for (int i = 0; i < 3; ++i) {
    engine::LinearStateRow<kStateDim> row;
    row.a = State::Random();
    row.b = 0.1 * i;
    row.knot = 2;
    rows.push_back(row);
  }
  engine::AugmentedLagrangianCost<kStateDim, kControlDim> cost(base, rows, 5);
  cost.set_penalty(30.0);
  // Multipliers from one update at a point where some rows are violated.
  std::vector<State> states(6, State::Zero());
  states[2] = State(0.3, -0.2, 0.1, 0.4, -0.3);
  cost.update_multipliers(states);
  const Control u(0.2, 0.3, -0.1);
  int pressed_points = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const State x = 0.5 * State::Random();
    bool near_kink = false;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      near_kink |= std::abs(cost.multipliers()[i] - cost.penalty() * cost.row_value(i, x)) < 1e-2;
    }
    if (near_kink) continue;
    engine::KnotDerivatives<kStateDim, kControlDim> d;
    cost.running_derivatives(2, x, u, &d);
    State lx = State::Zero();
    StateMatrix lxx = StateMatrix::Zero();
    if (d.state_terms) {
      lx = d.lx;
      lxx = d.lxx;
      ++pressed_points;
    }
    const double h = 1e-4;
    for (int j = 0; j < kStateDim; ++j) {
      const State e = h * State::Unit(j);
      const double fd = (cost.running(2, x + e, u) - cost.running(2, x - e, u)) / (2 * h);
      EXPECT_NEAR(lx[j], fd, 1e-6 * (1.0 + std::abs(fd)));
      for (int l = 0; l < kStateDim; ++l) {
        const State f = h * State::Unit(l);
        const double fd2 = (cost.running(2, x + e + f, u) - cost.running(2, x + e - f, u) -
                            cost.running(2, x - e + f, u) + cost.running(2, x - e - f, u)) / (4 * h * h);
        EXPECT_NEAR(lxx(j, l), fd2, 1e-5 * cost.penalty());
      }
    }
    // A knot without rows keeps the base cost's (no state terms for eq. 19).
    engine::KnotDerivatives<kStateDim, kControlDim> plain;
    cost.running_derivatives(1, x, u, &plain);
    EXPECT_FALSE(plain.state_terms);
    EXPECT_DOUBLE_EQ(cost.running(1, x, u), base.running(1, x, u));
  }
  EXPECT_GT(pressed_points, 5);  // the test saw pressed rows, not only flat psi
}

TEST(AugmentedLagrangianCost, RefusesARowOutsideTheHorizon) {
  const QuadraticCost base = test::paper_problem(kCase1, ActuatorSet::kHybrid).cost;
  engine::LinearStateRow<kStateDim> row;
  row.a = State::Unit(0);
  row.knot = 5;
  EXPECT_THROW((engine::AugmentedLagrangianCost<kStateDim, kControlDim>(base, {row}, 5)), std::invalid_argument);
}


// The default plan without its last stage: what the polish is given in plan_best.
// Without the carried straight line too, which alone brings Case 2 pneumatic to
// 0.0260793, 0.39 % above the certificate: the polish is tested from the plan that
// stopped 0.94 % above.
PlanResult unpolished_plan(const OptimalControlProblem& problem) {
  const AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  EscapeOptions options;
  options.mode_polish.enabled = false;
  options.carried_line_start = false;
  return plan_best(dynamics, problem, SlackLaw::kHard, 0.01, options);
}

// The cost the polish reports is its controls re-rolled under the hard law, and it is
// never above the given controls' own: from zero controls (no string taut at first:
// every schedule move is from a poor start), and from the default plan on a run where
// the certificate finds nothing cheaper (Case 1 motor: the polish has nothing to win).
// Both are exact comparisons of one computation (1e-12 relative for the re-roll, which
// repeats the same arithmetic).
TEST(SchedulePolish, IsNeverDearerThanItsInputAndReportsItsHardLawCost) {
  const AnalyticDynamics hard = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  const OptimalControlProblem pneumatic = test::paper_problem(kCase1, ActuatorSet::kPneumaticOnly);
  const OptimalControlProblem motor = test::paper_problem(kCase1, ActuatorSet::kMotorOnly);
  SchedulePolishOptions options;
  options.max_solves = 6;  // enough for moves; the property holds after any number
  const std::vector<std::pair<const OptimalControlProblem*, std::vector<Control>>> inputs = {
      {&pneumatic, std::vector<Control>(test::kHorizon, Control::Zero())},
      {&motor, unpolished_plan(motor).best.plan.controls}};
  for (const auto& [problem, controls] : inputs) {
    const SchedulePolishResult r = polish_schedule(hard, *problem, controls, options);
    AnalyticDynamics fresh = hard;
    EXPECT_NEAR(r.given_cost, hard_cost(fresh, *problem, controls), 1e-12 * r.given_cost);
    EXPECT_LE(r.cost, r.given_cost);
    EXPECT_NEAR(r.cost, hard_cost(fresh, *problem, r.controls), 1e-12 * r.cost);
    EXPECT_GE(r.solves, 1);
    EXPECT_LE(r.solves, options.max_solves);
    for (const Control& u : r.controls) EXPECT_EQ(apply_mask(problem->actuators, u), u);
  }
}

// Case 1 pneumatic under the hard law, from constant valve commands: the common
// problem of the polish tests that follow.
struct ConstantValves {
  AnalyticDynamics hard = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  OptimalControlProblem problem = test::paper_problem(kCase1, ActuatorSet::kPneumaticOnly);
  std::vector<Control> controls = std::vector<Control>(test::kHorizon, Control(0.45, 0.15, 0.0));
};

// A given first schedule: the controls' own hard-law rollout schedule reproduces the
// polish that derives it (same solves, same iterations, same cost), another schedule
// takes another path and is still never dearer than the controls, and a schedule of
// the wrong length is refused by name instead of read past its end.
TEST(SchedulePolish, StartsFromAGivenFirstSchedule) {
  const ConstantValves c;
  const auto& [hard, problem, controls] = c;
  SchedulePolishOptions options;
  options.max_solves = 4;
  AnalyticDynamics rolled = hard;
  const TautSchedule own = hard_schedule(hard.parameters(), rollout(rolled, problem.x0, controls));
  const SchedulePolishResult derived = polish_schedule(hard, problem, controls, options);
  const SchedulePolishResult given = polish_schedule(hard, problem, controls, own, options);
  EXPECT_EQ(given.cost, derived.cost);
  EXPECT_EQ(given.solves, derived.solves);
  EXPECT_EQ(given.iterations, derived.iterations);
  const TautSchedule all_taut(test::kHorizon, {true, true});
  ASSERT_NE(all_taut, own) << "the controls must leave a string slack somewhere";
  const SchedulePolishResult other = polish_schedule(hard, problem, controls, all_taut, options);
  EXPECT_NE(other.iterations, derived.iterations);
  EXPECT_LE(other.cost, other.given_cost);
  EXPECT_EQ(other.given_cost, derived.given_cost);
  const TautSchedule one_short(test::kHorizon - 1, {true, true});
  try {
    polish_schedule(hard, problem, controls, one_short, options);
    ADD_FAILURE() << "a schedule one knot short was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("first schedule"), std::string::npos) << e.what();
  }
}

// The memo (ankle/polish_memo.h) changes no bit: a polish with it equals the polish
// without it (controls, cost, solves, iterations), and the same polish again with the
// same memo answers every solve from it. A second polish from other controls shares
// only what it repeats. A memo made for another problem is refused by name. Which
// bug it catches: a key that missed the controls, the schedule or the rows flag would
// hand one solve another's answer (another cost, other controls); a hit not counted
// as a solve would let the budget run past max_solves and change the result.
TEST(SchedulePolish, MemoAnswersRepeatsWithTheSameBits) {
  const ConstantValves c;
  const auto& [hard, problem, first] = c;
  const std::vector<Control> second(test::kHorizon, Control(0.40, 0.20, 0.0));
  SchedulePolishOptions options;
  options.max_solves = 4;
  const SchedulePolishResult plain = polish_schedule(hard, problem, first, options);
  PolishMemo memo(hard, problem);
  const SchedulePolishResult recorded = polish_schedule(hard, problem, first, options, &memo);
  const SchedulePolishResult repeated = polish_schedule(hard, problem, first, options, &memo);
  for (const SchedulePolishResult* r : {&recorded, &repeated}) {
    EXPECT_EQ(r->cost, plain.cost);
    EXPECT_EQ(r->controls, plain.controls);
    EXPECT_EQ(r->solves, plain.solves);
    EXPECT_EQ(r->iterations, plain.iterations);
    EXPECT_EQ(r->flips_kept, plain.flips_kept);
  }
  EXPECT_EQ(plain.repeats, 0);
  EXPECT_EQ(recorded.repeats, 0) << "a polish never visits a schedule twice from the same controls";
  EXPECT_EQ(repeated.repeats, repeated.solves);
  EXPECT_EQ(memo.size(), recorded.solves);

  const SchedulePolishResult other_plain = polish_schedule(hard, problem, second, options);
  const SchedulePolishResult other = polish_schedule(hard, problem, second, options, &memo);
  EXPECT_EQ(other.cost, other_plain.cost);
  EXPECT_EQ(other.controls, other_plain.controls);
  EXPECT_EQ(other.iterations, other_plain.iterations);
  EXPECT_LT(other.repeats, other.solves) << "other controls are other solves";

  const OptimalControlProblem motor = test::paper_problem(kCase1, ActuatorSet::kMotorOnly);
  try {
    polish_schedule(hard, motor, std::vector<Control>(test::kHorizon, Control::Zero()), options, &memo);
    ADD_FAILURE() << "a memo made for another problem was accepted";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("memo"), std::string::npos) << e.what();
  }
}

// A PolishStop is asked at each incumbent (the first schedule's solve, then each
// cheaper neighbour) with its cost and budget left; ending there leaves the cheapest
// found so far, which is the same polish cut at as many solves. Catches a stop asked
// at rejected neighbours (more asks than incumbents, or a cost that does not fall), a
// wrong budget, a stop that drops the cheapest so far or solves on, and one that
// changes the search while it answers false.
TEST(SchedulePolish, StopEndsThePolishAtTheIncumbentItIsAskedAbout) {
  const ConstantValves c;
  const auto& [hard, problem, given] = c;
  SchedulePolishOptions options;
  options.max_solves = 8;
  const SchedulePolishResult plain = polish_schedule(hard, problem, given, options);
  ASSERT_GE(plain.flips_kept, 1) << "no incumbent after the first schedule: nothing to stop at";

  std::vector<TautSchedule> asked;
  std::vector<double> costs;
  std::vector<int> left;
  const SchedulePolishResult never = polish_schedule(hard, problem, given, options, nullptr, [&](const PolishPoint& p) {
    asked.push_back(p.schedule);
    costs.push_back(p.cost);
    left.push_back(p.solves_left);
    EXPECT_EQ(p.rounds_left, 0);
    return false;
  });
  EXPECT_EQ(never.cost, plain.cost);
  EXPECT_EQ(never.controls, plain.controls);
  EXPECT_EQ(never.solves, plain.solves);
  EXPECT_EQ(never.iterations, plain.iterations);
  EXPECT_FALSE(never.joined);
  ASSERT_EQ(static_cast<int>(asked.size()), 1 + plain.flips_kept) << "the first schedule and each incumbent";
  EXPECT_EQ(left[0], options.max_solves - 1) << "asked after the first solve";
  for (std::size_t i = 1; i < asked.size(); ++i) {
    EXPECT_LT(costs[i], costs[i - 1]) << "incumbent " << i;
    EXPECT_LT(left[i], left[i - 1]) << "incumbent " << i;
    EXPECT_NE(asked[i], asked[i - 1]);
  }
  EXPECT_EQ(costs.back(), plain.cost);

  for (int stop_at : {1, 2}) {
    int asks = 0;
    const SchedulePolishResult stopped =
        polish_schedule(hard, problem, given, options, nullptr, [&](const PolishPoint& p) {
          EXPECT_EQ(p.schedule, asked[static_cast<std::size_t>(asks)]) << "ask " << asks;
          return ++asks == stop_at;
        });
    EXPECT_TRUE(stopped.joined);
    EXPECT_EQ(stopped.flips_kept, stop_at - 1);
    EXPECT_EQ(stopped.solves, options.max_solves - left[static_cast<std::size_t>(stop_at - 1)]);
    EXPECT_EQ(stopped.cost, costs[static_cast<std::size_t>(stop_at - 1)]);
    SchedulePolishOptions cut = options;
    cut.max_solves = stopped.solves;
    const SchedulePolishResult prefix = polish_schedule(hard, problem, given, cut);
    EXPECT_EQ(stopped.cost, prefix.cost) << "stopped at ask " << stop_at;
    EXPECT_EQ(stopped.controls, prefix.controls);
    EXPECT_EQ(stopped.iterations, prefix.iterations);
  }
}

// Case 2, pneumatic only, default Wu: the search without the polish stops at 0.0262215,
// 0.94 % above the certificate's best, 0.0259777 (docs/certificate.md: IPOPT's own
// mode-schedule polish, which moves one switch of muscle 1 by one knot). The planner's
// polish, from the planner's plan and with its own solver, must reach it within issue
// 8's 0.1 %; without the rows (mode iteration) it stays at the plan's cost
// (docs/optimality.md).
TEST(SchedulePolish, ReachesTheCertificatesBestOnCase2Pneumatic) {
  const OptimalControlProblem problem = test::paper_problem(kCase2, ActuatorSet::kPneumaticOnly);
  const PlanResult before = unpolished_plan(problem);
  const AnalyticDynamics hard = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  const SchedulePolishResult r = polish_schedule(hard, problem, before.best.plan.controls);
  std::printf("case 2 pneumatic: plan %.7g, polished %.7g (%d solves, %d moves kept, %.0f ms)\n",
              before.best.cost, r.cost, r.solves, r.flips_kept, r.ms);
  EXPECT_GT(before.best.cost, 0.0259777 * 1.005) << "the search alone now reaches it: the test shows nothing";
  EXPECT_LE(r.cost, 0.0259777 * 1.001);
}

// A polish says whether its budget ended it. From constant valve commands two solves
// cannot scan a schedule's neighbours: exhausted. The same polish with room ends at a
// schedule with no cheaper neighbour, under its budget, not exhausted, and no dearer.
// Which bug it catches: a flag that is always false (plan_best would never extend a
// cut polish) or always true (it would extend every one).
TEST(SchedulePolish, SaysWhenItsBudgetEndedIt) {
  const ConstantValves c;
  const auto polish_with = [&c](int max_solves) {
    SchedulePolishOptions options;
    options.max_solves = max_solves;
    return polish_schedule(c.hard, c.problem, c.controls, options);
  };
  const SchedulePolishResult cut = polish_with(2);
  EXPECT_EQ(cut.solves, 2);
  EXPECT_TRUE(cut.exhausted);
  const SchedulePolishResult full = polish_with(200);
  EXPECT_FALSE(full.exhausted) << full.solves << " solves";
  EXPECT_LT(full.solves, 200);
  EXPECT_LE(full.cost, cut.cost);
}

// plan_best extends the polish that gave its best plan when that polish's budget ended
// it: with 2 solves per polish on Case 2 pneumatic (whose polish moves many times,
// ReachesTheCertificatesBestOnCase2Pneumatic), the plan lists "extended <best
// polish>" last and is no dearer than without it; with no extension budget, none.
TEST(SchedulePolish, PlanBestExtendsABestPolishItsBudgetCut) {
  const OptimalControlProblem problem = test::paper_problem(kCase2, ActuatorSet::kPneumaticOnly);
  const AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  EscapeOptions options;
  options.mode_polish.max_solves = 2;
  options.extended_polish_solves = 0;
  const PlanResult cut = plan_best(dynamics, problem, SlackLaw::kHard, 0.01, options);
  for (const StartReport& s : cut.starts) EXPECT_NE(s.label.rfind("extended ", 0), 0u) << s.label;
  ASSERT_EQ(cut.best_start.rfind("mode polish of ", 0), 0u) << cut.best_start;
  options.extended_polish_solves = 24;
  const PlanResult extended = plan_best(dynamics, problem, SlackLaw::kHard, 0.01, options);
  ASSERT_FALSE(extended.starts.empty());
  EXPECT_EQ(extended.starts.back().label, "extended " + cut.best_start);
  EXPECT_LE(extended.best.cost, cut.best.cost);
  std::printf("case 2 pneumatic, 2 solves per polish: %.9g; extended by 24: %.9g (%s)\n", cut.best.cost,
              extended.best.cost, extended.best_start.c_str());
}

// plan_best's last stage under the hard law: the cheapest distinct starts polished,
// each listed after the starts by the name it reports; the polished plan is the
// result, its trajectory the hard law's rollout of its controls (so the schedule's
// plant does not leak into the plan). Without joins, so that every polish runs its
// whole path (joins: the next test).
TEST(SchedulePolish, IsPlanBestsLastStageUnderTheHardLaw) {
  const OptimalControlProblem problem = test::paper_problem(kCase2, ActuatorSet::kPneumaticOnly);
  const AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  EscapeOptions options;
  options.join_polish_paths = false;
  const PlanResult r = plan_best(dynamics, problem, SlackLaw::kHard, 0.01, options);
  EXPECT_TRUE(r.best_start.rfind("mode polish of ", 0) == 0 || r.best_start.rfind("extended mode polish of ", 0) == 0)
      << r.best_start;
  const auto polished = std::find_if(r.starts.begin(), r.starts.end(), [](const StartReport& s) {
    return s.label.rfind("mode polish of ", 0) == 0;
  });
  const long count = std::distance(polished, r.starts.end());
  EXPECT_GE(count, 1);
  EXPECT_LE(count, max_polishes(options));
  std::set<std::string> sources;
  for (auto it = polished; it != r.starts.end(); ++it) {
    if (it->label.rfind("extended mode polish of ", 0) == 0) {  // the best polish, extended
      EXPECT_EQ(std::next(it), r.starts.end()) << "the extension comes last";
      const std::string of = it->label.substr(std::string("extended ").size());
      EXPECT_TRUE(std::any_of(polished, it, [&](const StartReport& s) { return s.label == of; })) << it->label;
      continue;
    }
    EXPECT_EQ(it->label.rfind("mode polish of ", 0), 0u) << "the polishes come last: " << it->label;
    // "<start>" (its plan under the hard law), "<start> (smooth W)" (its stage at width W)
    // or "<start> (smooth W; own modes)" (that stage from its own states' schedule)
    const std::string polished_plan = it->label.substr(std::string("mode polish of ").size());
    EXPECT_TRUE(sources.insert(polished_plan).second) << "polished twice: " << polished_plan;
    const std::string source = polished_plan.substr(0, polished_plan.find(" (smooth "));
    EXPECT_TRUE(std::any_of(r.starts.begin(), polished, [&](const StartReport& s) { return s.label == source; }))
        << "not a listed start: " << source;
  }
  EXPECT_TRUE(std::any_of(polished, r.starts.end(), [&](const StartReport& s) {
    return s.label == r.best_start && s.cost == r.best.cost;
  }));
  // The stages at each polished width and at the last one (0.0005) are candidates.
  for (const std::string width : {" (smooth 0.005)", " (smooth 0.0005)"}) {
    EXPECT_TRUE(std::any_of(polished, r.starts.end(), [&](const StartReport& s) {
      return s.label.size() > width.size() && s.label.compare(s.label.size() - width.size(), width.size(), width) == 0;
    })) << "no stage polished at" << width;
  }
  // A stage polished from its own modes follows the same stage polished from its
  // hard-law rollout (here some stages' own schedules differ from their rollouts'). Its
  // first fixed-schedule solve is under another schedule, so its iterations differ: the
  // same count would be the same polish twice (a stage whose states were lost).
  const std::string own = "; own modes)";
  int own_modes = 0;
  for (auto it = polished; it != r.starts.end(); ++it) {
    if (!it->label.ends_with(own) || it->label.rfind("extended ", 0) == 0) continue;
    ++own_modes;
    ASSERT_NE(it, polished);
    EXPECT_EQ(std::prev(it)->label, it->label.substr(0, it->label.size() - own.size()) + ")");
    EXPECT_NE(std::prev(it)->iterations, it->iterations) << it->label;
  }
  EXPECT_GE(own_modes, 1);
  EXPECT_LE(r.best.cost, 0.0259777 * 1.001);
  AnalyticDynamics fresh = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  const std::vector<State> replay = rollout(fresh, problem.x0, r.best.plan.controls);
  for (std::size_t k = 0; k < replay.size(); ++k) {
    ASSERT_LT((replay[k] - r.best.plan.states[k]).cwiseAbs().maxCoeff(), 1e-12) << "state " << k;
  }
  EXPECT_EQ(r.best.plan.gains.size(), static_cast<std::size_t>(problem.horizon));
}

// The plan's polishes stop where an earlier one has been (EscapeOptions::
// join_polish_paths, ankle/polish_paths.h). The plan is the same on two threads as on
// one (a pool of no workers runs the polishes one after another on the planning
// thread), so no join depends on timing; each joined polish names one listed at least
// two places before it; and the plan costs what it costs without joins, to the
// polish's own convergence (its solves stop at a relative cost change of 1e-10), in
// fewer iterations. Catches a join decided by which thread got there first, a join of
// the polish just before, and joins that lose the plan's optimum.
TEST(SchedulePolish, PolishesJoinEarlierOnesWithoutChangingThePlan) {
  const OptimalControlProblem problem = test::paper_problem(kCase2, ActuatorSet::kPneumaticOnly);
  const AnalyticDynamics dynamics = test::analytic_dynamics(SlackLaw::kHard, 0.01);
  const EscapeOptions options;
  const PlanResult two = plan_best(dynamics, problem, SlackLaw::kHard, 0.01, options);
  ThreadPool none(0);
  PlanHooks sequential;
  sequential.pool = &none;
  const PlanResult one = plan_best(dynamics, problem, SlackLaw::kHard, 0.01, options, sequential);
  EXPECT_EQ(two.best.cost, one.best.cost);
  EXPECT_EQ(two.best.plan.controls, one.best.plan.controls);
  EXPECT_EQ(two.best_start, one.best_start);
  ASSERT_EQ(two.starts.size(), one.starts.size());
  int joined = 0, iterations = 0;
  for (std::size_t k = 0; k < two.starts.size(); ++k) {
    const StartReport& s = two.starts[k];
    EXPECT_EQ(s.label, one.starts[k].label);
    EXPECT_EQ(s.cost, one.starts[k].cost) << s.label;
    EXPECT_EQ(s.joined, one.starts[k].joined) << s.label;
    iterations += s.iterations;
    if (s.joined.empty()) continue;
    ++joined;
    const auto target = std::find_if(two.starts.begin(), two.starts.end(),
                                     [&](const StartReport& t) { return t.label == s.joined; });
    ASSERT_NE(target, two.starts.end()) << s.label << " joined " << s.joined << ", not a listed polish";
    EXPECT_EQ(target->label.rfind("mode polish of ", 0), 0u) << target->label;
    EXPECT_GE(static_cast<long>(k) - std::distance(two.starts.begin(), target), PolishPaths::kGap) << s.label;
  }
  EXPECT_GE(joined, 1) << "no polish met an earlier one's path: the test shows nothing";

  EscapeOptions apart = options;
  apart.join_polish_paths = false;
  const PlanResult alone = plan_best(dynamics, problem, SlackLaw::kHard, 0.01, apart);
  int alone_iterations = 0;
  for (const StartReport& s : alone.starts) {
    EXPECT_TRUE(s.joined.empty()) << s.label;
    alone_iterations += s.iterations;
  }
  std::printf("case 2 pneumatic: %d polishes joined; %.12g in %d iterations, without joins %.12g in %d\n", joined,
              two.best.cost, iterations, alone.best.cost, alone_iterations);
  EXPECT_LE(two.best.cost, alone.best.cost * (1.0 + 1e-9));
  EXPECT_LT(iterations, alone_iterations);
}

}  // namespace
}  // namespace has
