// A small box-constrained QP, minimise 0.5 x'Hx + g'x subject to lower <= x <= upper,
// by projected Newton (Bertsekas 1982, as used for control-limited DDP by Tassa,
// Mansard and Todorov 2014). MuJoCo 2.2.2 has no mju_boxQP, so it is written here,
// fixed to the ankle's three controls.
#pragma once

#include <array>

#include <Eigen/Cholesky>

#include "model/plant_types.h"

namespace has {

using ControlHessian = Eigen::Matrix<double, kControlDim, kControlDim>;
using ControlMask = std::array<bool, kControlDim>;

enum class BoxQpStatus {
  kConverged,          // projected gradient below tolerance, or every control clamped
  kNotPositiveDefinite,// the Hessian restricted to the free controls is not positive definite
  kMaxIterations,
  kNoDescent,          // the line search could not decrease the objective (numerically flat)
};

struct BoxQpResult {
  Control x = Control::Zero();
  ControlMask free{};  // free[k]: x[k] is not held at a bound by the gradient
  BoxQpStatus status = BoxQpStatus::kConverged;
  int iterations = 0;  // projected-Newton iterations; 0 when the Newton point is inside
  // Cholesky factor of restrict_to_free(H, free), unless status is kNotPositiveDefinite:
  // the backward pass forms the feedback gains with it instead of factorising again.
  Eigen::LLT<ControlHessian> factor;
  ControlMask factor_free{};  // the free set `factor` belongs to (== free when valid)
};

// `warm` is the starting guess (projected into the box first). When the Newton point
// of the controls that are not pinned (lower == upper) lies inside the box it is
// returned at once, with one factorisation; otherwise projected Newton from `warm`.
BoxQpResult solve_box_qp(const ControlHessian& H, const Control& g, const Control& lower,
                         const Control& upper, const Control& warm);

// The Hessian with the rows and columns of fixed controls replaced by the identity's:
// solving with it gives the free block's solution and zeros on the fixed rows, which is
// how both the QP's Newton step and DDP's clamped feedback gains are formed.
ControlHessian restrict_to_free(const ControlHessian& H, const ControlMask& free);

}  // namespace has
