#include "certify/certificate_starts.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace has {
namespace {

LabelledStart rolled_out(const TranscriptionProblem& problem, std::string label,
                         std::vector<Control> controls) {
  std::vector<State> states = roll_out(problem, problem.plant, controls);
  return {std::move(label), {std::move(states), std::move(controls)}};
}

Control clamped(const Control& u, const ControlBounds& box) {
  return u.cwiseMax(box.lower).cwiseMin(box.upper);
}

}  // namespace

std::vector<LabelledStart> certificate_starts(const TranscriptionProblem& problem,
                                              const std::vector<Control>* ilqg_controls,
                                              const StartOptions& options) {
  const int N = problem.horizon;
  const ControlBounds box = problem.effective_bounds();
  std::vector<LabelledStart> starts;
  if (ilqg_controls) {
    if (static_cast<int>(ilqg_controls->size()) != N) {
      throw std::invalid_argument("certify: the ILQG plan has " +
                                  std::to_string(ilqg_controls->size()) + " controls, the horizon is " +
                                  std::to_string(N));
    }
    std::vector<Control> controls(N);
    for (int k = 0; k < N; ++k) controls[k] = clamped((*ilqg_controls)[k], box);
    starts.push_back(rolled_out(problem, "ilqg", std::move(controls)));
    starts.back().warm = true;
  }
  const Control zero = clamped(Control::Zero(), box);
  starts.push_back(rolled_out(problem, "zero", std::vector<Control>(N, zero)));

  LabelledStart line{"straight line", {std::vector<State>(N + 1), std::vector<Control>(N, zero)}};
  for (int k = 0; k <= N; ++k) {
    const double s = static_cast<double>(k) / N;
    line.guess.states[k] = problem.x0 + s * (problem.x_des - problem.x0);
  }
  starts.push_back(std::move(line));

  if (control_enabled(problem.actuators, kValve1) && control_enabled(problem.actuators, kValve2)) {
    for (double level : options.co_contraction_levels) {
      const Control u = clamped(Control(level, level, 0.0), box);
      char label[48];
      std::snprintf(label, sizeof label, "co-contraction %g", level);
      starts.push_back(rolled_out(problem, label, std::vector<Control>(N, u)));
    }
  }

  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int pieces = std::clamp(options.random_pieces, 1, N);
  for (int s = 0; s < options.random_starts; ++s) {
    std::vector<Control> controls(N);
    for (int piece = 0; piece < pieces; ++piece) {
      Control u;
      for (int j = 0; j < kControlDim; ++j) u[j] = box.lower[j] + unit(rng) * (box.upper[j] - box.lower[j]);
      for (int k = piece * N / pieces; k < (piece + 1) * N / pieces; ++k) controls[k] = u;
    }
    starts.push_back(rolled_out(problem, "random " + std::to_string(s + 1), std::move(controls)));
  }
  return starts;
}

}  // namespace has
