#include "certify/transcription_nlp.h"

#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>

#include <algorithm>
#include <array>

#include "model/string_margins.h"
#include "model/step_second_derivatives.h"

namespace has {
namespace {

constexpr double kInfinity = 2e19;  // beyond IPOPT's nlp_{lower,upper}_bound_inf

// The entries of A = dF/dx that can be non-zero (reference_dynamics.h): the
// activations' diagonal, theta from omega, omega from (theta, omega, P1, P2, i)
// (eqs. 2-7); the MuJoCo scheme's theta+ uses omega+, so its theta row is full too.
std::vector<std::pair<int, int>> state_jacobian_pattern(DiscreteScheme scheme) {
  std::vector<std::pair<int, int>> pattern = {{kTheta, kTheta}, {kTheta, kOmega}};
  if (scheme == DiscreteScheme::kMujocoEuler) {
    for (int c : {kP1, kP2, kCurrent}) pattern.push_back({kTheta, c});
  }
  for (int c = 0; c < kStateDim; ++c) pattern.push_back({kOmega, c});
  for (int r : {kP1, kP2, kCurrent}) pattern.push_back({r, r});
  return pattern;
}

// B = dF/du: each control drives its own activation (eqs. 1 and 4).
std::vector<std::pair<int, int>> control_jacobian_pattern() {
  return {{kP1, kValve1}, {kP2, kValve2}, {kCurrent, kMotor}};
}

// The lower triangle of the x-block of step_hessian: (theta, P1, P2) only.
std::vector<std::pair<int, int>> step_hessian_pattern() {
  return {{kTheta, kTheta}, {kP1, kTheta}, {kP2, kTheta}, {kP1, kP1}, {kP2, kP2}};
}

std::string status_name(Ipopt::SolverReturn status, bool deadline_hit) {
  switch (status) {
    case Ipopt::SUCCESS: return "success";
    case Ipopt::MAXITER_EXCEEDED: return "max_iterations";
    case Ipopt::CPUTIME_EXCEEDED: return "cpu_time";
    case Ipopt::STOP_AT_TINY_STEP: return "tiny_step";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "acceptable";
    case Ipopt::LOCAL_INFEASIBILITY: return "local_infeasibility";
    case Ipopt::USER_REQUESTED_STOP: return deadline_hit ? "cpu_time" : "user_stop";
    case Ipopt::DIVERGING_ITERATES: return "diverging";
    case Ipopt::RESTORATION_FAILURE: return "restoration_failure";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "step_error";
    case Ipopt::INVALID_NUMBER_DETECTED: return "invalid_number";
    default: return "ipopt_error";
  }
}

}  // namespace

TranscriptionNlp::TranscriptionNlp(const TranscriptionProblem& problem,
                                   const PlantParameters& stage_plant,
                                   const TranscriptionGuess& guess, const Multipliers* warm,
                                   const ModeSchedule* modes, double cpu_deadline)
    : problem_(problem),
      plant_(stage_plant),
      knot_plant_(stage_plant),
      guess_(guess),
      warm_(warm ? *warm : Multipliers{}),
      modes_(modes ? *modes : ModeSchedule{}),
      cpu_deadline_(cpu_deadline),
      horizon_(problem.horizon),
      a_pattern_(state_jacobian_pattern(problem.scheme)),
      b_pattern_(control_jacobian_pattern()),
      h_pattern_(step_hessian_pattern()) {
  knot_plant_.slack = SlackLaw::kGiven;
}

const PlantParameters& TranscriptionNlp::plant_at(int k) {
  if (modes_.taut.empty()) return plant_;
  for (int i = 0; i < 2; ++i) knot_plant_.given_flags[i] = modes_.taut[k][i] ? 1.0 : 0.0;
  return knot_plant_;
}

State TranscriptionNlp::state_at(const Ipopt::Number* z, int k) const {
  if (k == 0) return problem_.x0;
  return Eigen::Map<const State>(z + state_index(k));
}

Control TranscriptionNlp::control_at(const Ipopt::Number* z, int k) const {
  return Eigen::Map<const Control>(z + control_index(k));
}

bool TranscriptionNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  const int N = horizon_;
  n = N * (kStateDim + kControlDim);
  m = N * kStateDim + mode_rows();
  nnz_jac_g = N * (kStateDim + static_cast<int>(b_pattern_.size())) +
              (N - 1) * static_cast<int>(a_pattern_.size()) + 2 * mode_rows();
  nnz_h_lag = (N - 1) * static_cast<int>(h_pattern_.size()) + kStateDim + N * kControlDim;
  index_style = C_STYLE;
  return true;
}

bool TranscriptionNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                       Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  const ControlBounds box = problem_.effective_bounds();
  for (int i = 0; i < control_index(0); ++i) {
    x_l[i] = -kInfinity;
    x_u[i] = kInfinity;
  }
  for (int k = 0; k < horizon_; ++k) {
    for (int j = 0; j < kControlDim; ++j) {
      x_l[control_index(k) + j] = box.lower[j];
      x_u[control_index(k) + j] = box.upper[j];
    }
  }
  const int dynamics_rows = horizon_ * kStateDim;
  for (int i = 0; i < dynamics_rows; ++i) g_l[i] = g_u[i] = 0.0;
  for (int k = 1; k < horizon_ && mode_rows() > 0; ++k) {
    for (int i = 0; i < 2; ++i) {
      const int row = dynamics_rows + 2 * (k - 1) + i;
      const bool taut = modes_.taut[k][i];
      g_l[row] = taut ? kModeMargin : -kInfinity;
      g_u[row] = taut ? kInfinity : -kModeMargin;
    }
  }
  return n == control_index(horizon_) && m == dynamics_rows + mode_rows();
}

bool TranscriptionNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x,
                                          bool init_z, Ipopt::Number* z_L, Ipopt::Number* z_U,
                                          Ipopt::Index m, bool init_lambda,
                                          Ipopt::Number* lambda) {
  if (init_z || init_lambda) {
    if (static_cast<Ipopt::Index>(warm_.z_lower.size()) != n ||
        static_cast<Ipopt::Index>(warm_.lambda.size()) != m) {
      return false;
    }
    std::copy(warm_.z_lower.begin(), warm_.z_lower.end(), z_L);
    std::copy(warm_.z_upper.begin(), warm_.z_upper.end(), z_U);
    std::copy(warm_.lambda.begin(), warm_.lambda.end(), lambda);
  }
  if (!init_x) return true;
  for (int k = 1; k <= horizon_; ++k) {
    Eigen::Map<State>(x + state_index(k)) = guess_.states[k];
  }
  for (int k = 0; k < horizon_; ++k) {
    Eigen::Map<Control>(x + control_index(k)) = guess_.controls[k];
  }
  return true;
}

bool TranscriptionNlp::eval_f(Ipopt::Index /*n*/, const Ipopt::Number* z, bool /*new_x*/,
                              Ipopt::Number& obj_value) {
  double running = 0.0;
  for (int k = 0; k < horizon_; ++k) {
    const Control u = control_at(z, k);
    running += u.dot(problem_.Wu.cwiseProduct(u));
  }
  const State e = problem_.x_des - state_at(z, horizon_);
  obj_value = e.dot(problem_.Wx.cwiseProduct(e)) + problem_.dt * running;
  return true;
}

bool TranscriptionNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* z, bool /*new_x*/,
                                   Ipopt::Number* grad_f) {
  for (int i = 0; i < n; ++i) grad_f[i] = 0.0;
  Eigen::Map<State>(grad_f + state_index(horizon_)) =
      2.0 * problem_.Wx.cwiseProduct(state_at(z, horizon_) - problem_.x_des);
  for (int k = 0; k < horizon_; ++k) {
    Eigen::Map<Control>(grad_f + control_index(k)) =
        2.0 * problem_.dt * problem_.Wu.cwiseProduct(control_at(z, k));
  }
  return true;
}

bool TranscriptionNlp::eval_g(Ipopt::Index /*n*/, const Ipopt::Number* z, bool /*new_x*/,
                              Ipopt::Index /*m*/, Ipopt::Number* g) {
  for (int k = 0; k < horizon_; ++k) {
    const State next =
        discrete_step(plant_at(k), problem_.scheme, problem_.dt, state_at(z, k), control_at(z, k));
    Eigen::Map<State>(g + k * kStateDim) = state_at(z, k + 1) - next;
  }
  for (int k = 1; k < horizon_ && mode_rows() > 0; ++k) {
    const std::array<double, 2> margins = string_margins(plant_, state_at(z, k));
    g[horizon_ * kStateDim + 2 * (k - 1)] = margins[0];
    g[horizon_ * kStateDim + 2 * (k - 1) + 1] = margins[1];
  }
  return true;
}

bool TranscriptionNlp::eval_jac_g(Ipopt::Index /*n*/, const Ipopt::Number* z, bool /*new_x*/,
                                  Ipopt::Index /*m*/, Ipopt::Index nele_jac, Ipopt::Index* iRow,
                                  Ipopt::Index* jCol, Ipopt::Number* values) {
  int e = 0;
  if (values == nullptr) {
    for (int k = 0; k < horizon_; ++k) {
      const int row = k * kStateDim;
      for (int i = 0; i < kStateDim; ++i, ++e) {
        iRow[e] = row + i;
        jCol[e] = state_index(k + 1) + i;
      }
      if (k >= 1) {
        for (const auto& [r, c] : a_pattern_) {
          iRow[e] = row + r;
          jCol[e++] = state_index(k) + c;
        }
      }
      for (const auto& [r, c] : b_pattern_) {
        iRow[e] = row + r;
        jCol[e++] = control_index(k) + c;
      }
    }
    for (int k = 1; k < horizon_ && mode_rows() > 0; ++k) {
      for (int i = 0; i < 2; ++i) {
        const int row = horizon_ * kStateDim + 2 * (k - 1) + i;
        iRow[e] = row;
        jCol[e++] = state_index(k) + kTheta;
        iRow[e] = row;
        jCol[e++] = state_index(k) + (i == 0 ? kP1 : kP2);
      }
    }
    return e == nele_jac;
  }
  StateMatrix A;
  ControlMatrix B;
  for (int k = 0; k < horizon_; ++k) {
    discrete_step(plant_at(k), problem_.scheme, problem_.dt, state_at(z, k), control_at(z, k), &A, &B);
    for (int i = 0; i < kStateDim; ++i) values[e++] = 1.0;
    if (k >= 1) {
      for (const auto& [r, c] : a_pattern_) values[e++] = -A(r, c);
    }
    for (const auto& [r, c] : b_pattern_) values[e++] = -B(r, c);
  }
  // margin_i = L0 keps P_i -+ r theta (model/muscle.h): linear, no Hessian term.
  for (int k = 1; k < horizon_ && mode_rows() > 0; ++k) {
    for (double side : {1.0, -1.0}) {
      values[e++] = -side * plant_.r;
      values[e++] = plant_.L0 * plant_.keps;
    }
  }
  return e == nele_jac;
}

bool TranscriptionNlp::eval_h(Ipopt::Index /*n*/, const Ipopt::Number* z, bool /*new_x*/,
                              Ipopt::Number obj_factor, Ipopt::Index /*m*/,
                              const Ipopt::Number* lambda, bool /*new_lambda*/,
                              Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
                              Ipopt::Number* values) {
  int e = 0;
  if (values == nullptr) {
    // x_k (k = 1 .. N-1) enters g_k = x_{k+1} - F(x_k, u_k); F is linear in u.
    for (int k = 1; k < horizon_; ++k) {
      for (const auto& [r, c] : h_pattern_) {
        iRow[e] = state_index(k) + r;
        jCol[e++] = state_index(k) + c;
      }
    }
    for (int i = 0; i < kStateDim; ++i, ++e) iRow[e] = jCol[e] = state_index(horizon_) + i;
    for (int k = 0; k < horizon_; ++k) {
      for (int j = 0; j < kControlDim; ++j, ++e) iRow[e] = jCol[e] = control_index(k) + j;
    }
    return e == nele_hess;
  }
  for (int k = 1; k < horizon_; ++k) {
    const State multiplier = Eigen::Map<const State>(lambda + k * kStateDim);
    const StepHessian H = step_hessian(plant_at(k), problem_.scheme, problem_.dt, state_at(z, k),
                                       control_at(z, k), multiplier);
    for (const auto& [r, c] : h_pattern_) values[e++] = -H(r, c);
  }
  for (int i = 0; i < kStateDim; ++i) values[e++] = obj_factor * 2.0 * problem_.Wx[i];
  for (int k = 0; k < horizon_; ++k) {
    for (int j = 0; j < kControlDim; ++j) {
      values[e++] = obj_factor * 2.0 * problem_.dt * problem_.Wu[j];
    }
  }
  return e == nele_hess;
}

void TranscriptionNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n,
                                         const Ipopt::Number* z, const Ipopt::Number* z_L,
                                         const Ipopt::Number* z_U, Ipopt::Index m,
                                         const Ipopt::Number* /*g*/, const Ipopt::Number* lambda,
                                         Ipopt::Number obj_value,
                                         const Ipopt::IpoptData* ip_data,
                                         Ipopt::IpoptCalculatedQuantities* ip_cq) {
  solution_.point.states.resize(horizon_ + 1);
  solution_.point.controls.resize(horizon_);
  for (int k = 0; k <= horizon_; ++k) solution_.point.states[k] = state_at(z, k);
  for (int k = 0; k < horizon_; ++k) solution_.point.controls[k] = control_at(z, k);
  solution_.multipliers = {std::vector<double>(z_L, z_L + n), std::vector<double>(z_U, z_U + n),
                           std::vector<double>(lambda, lambda + m)};
  solution_.objective = obj_value;
  solution_.status = status_name(status, deadline_hit_);
  solution_.success = status == Ipopt::SUCCESS;
  if (ip_data) solution_.iterations = ip_data->iter_count();
  if (ip_cq) {
    solution_.kkt.primal_infeasibility =
        ip_cq->unscaled_curr_nlp_constraint_violation(Ipopt::NORM_MAX);
    solution_.kkt.dual_infeasibility = ip_cq->unscaled_curr_dual_infeasibility(Ipopt::NORM_MAX);
    solution_.kkt.complementarity = ip_cq->unscaled_curr_complementarity(0.0, Ipopt::NORM_MAX);
  }
}

bool TranscriptionNlp::intermediate_callback(
    Ipopt::AlgorithmMode /*mode*/, Ipopt::Index /*iter*/, Ipopt::Number /*obj_value*/,
    Ipopt::Number /*inf_pr*/, Ipopt::Number /*inf_du*/, Ipopt::Number /*mu*/,
    Ipopt::Number /*d_norm*/, Ipopt::Number /*regularization_size*/, Ipopt::Number /*alpha_du*/,
    Ipopt::Number /*alpha_pr*/, Ipopt::Index /*ls_trials*/, const Ipopt::IpoptData* /*ip_data*/,
    Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) {
  deadline_hit_ = thread_cpu_seconds() > cpu_deadline_;
  return !deadline_hit_;
}

}  // namespace has
