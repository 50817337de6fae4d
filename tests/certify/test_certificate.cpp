// certify/: the IPOPT certificate on the paper's problems and on a smooth problem
// where ILQG (engine/) converges tightly, the honesty of the reported cost, the KKT
// residuals, the masks, and the adjoint gradient behind the projected-gradient check.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "certify/certificate.h"
#include "certify/reduced_gradient.h"
#include "ankle/analytic_dynamics.h"
#include "ankle/ilqg.h"
#include "paper_transcription.h"

namespace has {
namespace {

using test::paper_transcription;

// At IPOPT's final iterate a control at distance d from a bound carries a bound
// multiplier z with z d <= complementarity (tol 1e-10), and the reduced gradient there
// is z plus the dual infeasibility (< 1e-8); the projection counts min(z, d) <=
// sqrt(z d). So the projected gradient is below sqrt(1e-10) + 1e-8 at a certified
// optimum, while a wrong cost, Jacobian or sparsity pattern leaves gradients of the
// problem's own scale (1e-3 and up).
const double kProjectedGradientBound = std::sqrt(1e-10) + 1e-8;

// Case 1 motor-only of the paper is certified once for the tests that read it (~1 s).
const CertifyResult& case1_motor() {
  static const CertifyResult result = certify(paper_transcription(1, ActuatorSet::kMotorOnly), nullptr);
  return result;
}

TEST(Certificate, Case1MotorOnlyReachesTheBestKnownCost) {
  // Issue 8's best known cost, given to 5 digits: 3.6144e-5 (relative 1e-3 covers the
  // rounding of the fifth digit with room for IPOPT's tolerance).
  const CertifyResult& r = case1_motor();
  EXPECT_NEAR(r.best_cost, 3.6144e-5, 3.6144e-5 * 1e-3) << "best start " << r.best_start;
  EXPECT_GE(r.starts.size(), 5u) << "ilqg absent: zero, straight line, 3 random";
}

TEST(Certificate, ReportedCostIsTheCostOfTheBestControlsRerolledFromX0) {
  const TranscriptionProblem problem = paper_transcription(1, ActuatorSet::kMotorOnly);
  const CertifyResult& r = case1_motor();
  ASSERT_EQ(r.controls.size(), 150u);
  const std::vector<State> rolled = roll_out(problem, problem.plant, r.controls);
  ASSERT_EQ(r.states.size(), rolled.size());
  for (std::size_t k = 0; k < rolled.size(); ++k) EXPECT_EQ(r.states[k], rolled[k]) << k;
  EXPECT_EQ(r.best_cost, transcription_cost(problem, rolled, r.controls)) << "bit for bit";
  for (const CertifyStart& s : r.starts) EXPECT_GE(s.cost, r.best_cost) << s.label;
}

TEST(Certificate, KktResidualsAtTheReportedOptimumAreSmall) {
  // The final stage stops at IPOPT tol 1e-10 on the scaled NLP error; IPOPT scales
  // the objective and constraints by at most 100 (gradient-based scaling), so the
  // unscaled residuals are below 1e-8. The projected reduced gradient is an
  // independent check (single shooting, exact Jacobians): see kProjectedGradientBound.
  const CertifyResult& r = case1_motor();
  EXPECT_EQ(r.kkt_stage, "hard");
  EXPECT_LT(r.kkt.primal_infeasibility, 1e-8);
  EXPECT_LT(r.kkt.dual_infeasibility, 1e-8);
  EXPECT_LT(r.kkt.complementarity, 1e-8);
  EXPECT_LT(r.max_constraint_violation, 1e-8);
  EXPECT_LT(r.projected_gradient, kProjectedGradientBound);
}

TEST(Certificate, MaskedControlsAreExactlyZero) {
  const CertifyResult& motor = case1_motor();
  for (const Control& u : motor.controls) {
    EXPECT_EQ(u[kValve1], 0.0);
    EXPECT_EQ(u[kValve2], 0.0);
  }
  // A short pneumatic-only problem (0.5 s) starting with both muscles pressurised,
  // so that the valves can act within the horizon (from zero pressures they cannot:
  // the pressure time constant Lp / Rp is 1 s).
  TranscriptionProblem pneumatic = paper_transcription(1, ActuatorSet::kPneumaticOnly);
  pneumatic.horizon = 50;
  pneumatic.x0 = State(-0.7, 0.0, 0.6, 0.6, 0.0);
  const CertifyResult r = certify(pneumatic, nullptr);
  ASSERT_EQ(r.controls.size(), 50u);
  double valve_use = 0.0;
  for (const Control& u : r.controls) {
    EXPECT_EQ(u[kMotor], 0.0);
    valve_use += u[kValve1] + u[kValve2];
  }
  EXPECT_GT(valve_use, 1.0) << "the valves should move the ankle";
  EXPECT_LT(r.best_cost, transcription_cost(pneumatic, roll_out(pneumatic, pneumatic.plant,
                                                                 std::vector<Control>(50, Control::Zero())),
                                            std::vector<Control>(50, Control::Zero())));
}

// A smooth problem (the logistic flag at width 0.05, hybrid, 0.8 s) on which ILQG
// converges tightly from zero controls.
TranscriptionProblem smooth_problem() {
  TranscriptionProblem problem = paper_transcription(1, ActuatorSet::kHybrid);
  problem.horizon = 80;
  problem.plant.slack = SlackLaw::kSmooth;
  problem.plant.slack_width = 0.05;
  return problem;
}

OptimalControlProblem as_ilqg_problem(const TranscriptionProblem& t) {
  OptimalControlProblem p;
  p.x0 = t.x0;
  p.horizon = t.horizon;
  p.cost.x_des = t.x_des;
  p.cost.Wx = t.Wx;
  p.cost.Wu = t.Wu;
  p.cost.dt = t.dt;
  p.bounds = t.bounds;
  p.actuators = t.actuators;
  return p;
}

TEST(Certificate, AgreesWithATightlyConvergedIlqgOnASmoothProblem) {
  const TranscriptionProblem problem = smooth_problem();
  AnalyticDynamics dynamics(problem.plant, problem.scheme, problem.dt);
  IlqgOptions tight;
  tight.cost_tolerance = 1e-13;
  tight.gradient_tolerance = 1e-10;
  tight.max_iterations = 2000;
  const IlqgResult ilqg = solve_ilqg(dynamics, as_ilqg_problem(problem),
                                     std::vector<Control>(problem.horizon, Control::Zero()), tight);
  ASSERT_TRUE(is_converged(ilqg.termination)) << to_string(ilqg.termination);
  const CertifyResult r = certify(problem, &ilqg.plan.controls);
  EXPECT_EQ(r.ilqg_cost, transcription_cost(problem, roll_out(problem, problem.plant, ilqg.plan.controls),
                                            ilqg.plan.controls));
  EXPECT_NEAR(r.ilqg_cost, ilqg.cost, 1e-12 * ilqg.cost) << "the same problem, the same rollout";
  // Both stop at a local optimum of the same smooth problem: ILQG when the relative
  // cost decrease is below 1e-13, IPOPT at KKT tol 1e-10. At a strict local minimum
  // the cost error is quadratic in the control error, so the two agree to ~1e-8
  // relative; 1e-6 leaves room and still catches any error in the transcription's
  // cost, dynamics or derivatives (which moves the optimum at first order).
  EXPECT_NEAR(r.best_cost, ilqg.cost, 1e-6 * ilqg.cost) << "best start " << r.best_start;
  const CertifyStart& from_ilqg = r.starts.front();
  ASSERT_EQ(from_ilqg.label, "ilqg");
  EXPECT_NEAR(from_ilqg.cost, ilqg.cost, 1e-6 * ilqg.cost);
  EXPECT_LT(r.projected_gradient, kProjectedGradientBound);
}

TEST(ReducedGradient, AgreesWithCentralDifferencesOfTheRolledOutCost) {
  TranscriptionProblem problem = smooth_problem();
  problem.horizon = 30;
  problem.x_des = State(0.1, -0.2, 0.3, 0.2, 0.1);
  problem.Wx = State(100.0, 20.0, 3.0, 2.0, 0.5);
  std::vector<Control> controls(problem.horizon);
  for (int k = 0; k < problem.horizon; ++k) {
    controls[k] = Control(0.2 + 0.01 * k, 0.7 - 0.015 * k, 0.4 * std::sin(0.3 * k));
  }
  const std::vector<Control> gradient = reduced_cost_gradient(problem, controls);
  const auto cost = [&](const std::vector<Control>& u) {
    return transcription_cost(problem, roll_out(problem, problem.plant, u), u);
  };
  const double h = 1e-6;
  for (int k = 0; k < problem.horizon; k += 7) {
    for (int j = 0; j < kControlDim; ++j) {
      std::vector<Control> up = controls, down = controls;
      up[k][j] += h;
      down[k][j] -= h;
      // Costs of order 10, curvature of order 1: truncation h^2 ~ 1e-12, rounding
      // eps * 10 / h ~ 1e-9.
      EXPECT_NEAR(gradient[k][j], (cost(up) - cost(down)) / (2 * h), 1e-7) << k << ", " << j;
    }
  }
}

TEST(Certificate, ConcurrentCallsGiveTheSequentialResult) {
  // The IPOPT solves take turns (certify/ipopt_solve.h); each call's result must be
  // the one it gets alone, bit for bit (IPOPT is deterministic), whatever the
  // interleaving. Two short, different motor-only problems (cheap: no valve starts);
  // the wall-time caps are far away.
  TranscriptionProblem motor = paper_transcription(2, ActuatorSet::kMotorOnly);
  motor.horizon = 40;
  TranscriptionProblem other = paper_transcription(1, ActuatorSet::kMotorOnly);
  other.horizon = 30;
  const CertifyResult motor_alone = certify(motor, nullptr);
  const CertifyResult other_alone = certify(other, nullptr);
  CertifyResult motor_threaded, other_threaded;
  std::thread a([&] { motor_threaded = certify(motor, nullptr); });
  std::thread b([&] { other_threaded = certify(other, nullptr); });
  a.join();
  b.join();
  EXPECT_EQ(motor_threaded.best_cost, motor_alone.best_cost);
  EXPECT_EQ(motor_threaded.controls, motor_alone.controls);
  EXPECT_EQ(other_threaded.best_cost, other_alone.best_cost);
  EXPECT_EQ(other_threaded.controls, other_alone.controls);
}

TEST(Certificate, StopsItsSolvesByIterationsAloneSoThatEveryMachineGetsTheSameAnswer) {
  // With CPU-time caps, random-2011-095's certificate was 0.0067 on one machine and
  // 0.0026 and 0.0062 on another (docs/certificate.md): a slower core, or a busy
  // hyperthread sibling, cut the same solves at other iterates.
  const CertifyOptions defaults;
  EXPECT_EQ(defaults.stage.max_cpu_seconds, SolveSettings::kNoCpuCap);
  EXPECT_EQ(defaults.final_stage.max_cpu_seconds, SolveSettings::kNoCpuCap);
  EXPECT_EQ(defaults.polish.solve.max_cpu_seconds, SolveSettings::kNoCpuCap);
  // A cap asked for still stops the solve, and says so.
  TranscriptionProblem problem = paper_transcription(1, ActuatorSet::kPneumaticOnly);
  problem.horizon = 40;
  const std::vector<Control> zero(problem.horizon, Control::Zero());
  const TranscriptionGuess guess{roll_out(problem, problem.plant, zero), zero};
  SolveSettings capped = defaults.stage;
  capped.max_cpu_seconds = 0.0;
  const StageSolution stopped = solve_transcription(problem, problem.plant, guess, capped);
  EXPECT_EQ(stopped.status, "cpu_time");
  EXPECT_LE(stopped.iterations, 1);
  const StageSolution free_to_run = solve_transcription(problem, problem.plant, guess, defaults.stage);
  EXPECT_NE(free_to_run.status, "cpu_time");
  EXPECT_GT(free_to_run.iterations, 1);
}

TEST(Certificate, RefusesABadProblemOrAPlanOfTheWrongLength) {
  TranscriptionProblem problem = paper_transcription(1, ActuatorSet::kMotorOnly);
  problem.horizon = 0;
  EXPECT_THROW(certify(problem, nullptr), std::invalid_argument);
  problem = paper_transcription(1, ActuatorSet::kMotorOnly);
  problem.Wu[kMotor] = -1.0;
  EXPECT_THROW(certify(problem, nullptr), std::invalid_argument);
  problem = paper_transcription(1, ActuatorSet::kMotorOnly);
  const std::vector<Control> short_plan(10, Control::Zero());
  EXPECT_THROW(certify(problem, &short_plan), std::invalid_argument);
}

}  // namespace
}  // namespace has
