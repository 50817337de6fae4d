// The direct transcription of a TranscriptionProblem as an Ipopt::TNLP (IPOPT 3.11):
//   z = [x_1 .. x_N, u_0 .. u_{N-1}]   (x_0 is fixed, not a variable)
//   g_k(z) = x_{k+1} - F(x_k, u_k) = 0,  k = 0 .. N-1
// with F = discrete_step under the stage's plant (its slack law and width), the
// constraint Jacobian from the exact A_k, B_k on their structural pattern, and the
// exact Hessian of the Lagrangian from model/step_second_derivatives.h. Masked
// controls are fixed variables (bounds [0, 0]). With a ModeSchedule the step uses the
// schedule's flags at each knot and the rows g_{N*5 + 2(k-1) + i} = margin_i(x_k),
// k = 1 .. N-1, hold the states to them (ipopt_solve.h). Internal to certify/: callers use
// solve_transcription (certify/ipopt_solve.h).
#pragma once

#include <utility>
#include <vector>

#include <IpTNLP.hpp>

#include "certify/ipopt_solve.h"
#include "certify/transcription_problem.h"

namespace has {

class TranscriptionNlp : public Ipopt::TNLP {
 public:
  TranscriptionNlp(const TranscriptionProblem& problem, const PlantParameters& stage_plant,
                   const TranscriptionGuess& guess, const Multipliers* warm,
                   const ModeSchedule* modes, double cpu_deadline);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda,
              Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter,
                             Ipopt::Number obj_value, Ipopt::Number inf_pr,
                             Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du,
                             Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // Filled by finalize_solution.
  const StageSolution& solution() const { return solution_; }
  bool deadline_hit() const { return deadline_hit_; }

 private:
  int state_index(int k) const { return (k - 1) * kStateDim; }  // x_k, k >= 1
  int control_index(int k) const { return horizon_ * kStateDim + k * kControlDim; }
  State state_at(const Ipopt::Number* z, int k) const;
  Control control_at(const Ipopt::Number* z, int k) const;
  // The plant of step k: the stage's, or with the schedule's flags at knot k.
  const PlantParameters& plant_at(int k);
  int mode_rows() const { return modes_.taut.empty() ? 0 : 2 * (horizon_ - 1); }

  const TranscriptionProblem& problem_;
  PlantParameters plant_;
  PlantParameters knot_plant_;  // plant_ under kGiven, its flags set per knot
  TranscriptionGuess guess_;
  Multipliers warm_;  // empty: IPOPT initialises the multipliers
  ModeSchedule modes_;  // empty: the stage plant's own slack law
  double cpu_deadline_;  // thread CPU seconds (ipopt_solve.h)
  int horizon_;
  // Structural non-zeros of A = dF/dx and B = dF/du, and of one x-block of the
  // Lagrangian Hessian (lower triangle), as (row, column) pairs.
  std::vector<std::pair<int, int>> a_pattern_, b_pattern_, h_pattern_;
  StageSolution solution_;
  bool deadline_hit_ = false;
};

}  // namespace has
