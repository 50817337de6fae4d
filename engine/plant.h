// The plant as the engine sees it: a discrete system x+ = F(x, u) of NX states and NU
// controls, with its Jacobians (paper eqs. 11 to 13 for the ankle). After Crocoddyl's
// ActionModel: step() is calc, linearize() is calcDiff into matrices the caller
// allocated once (the solver keeps one A_k, B_k per knot for the whole solve), and each
// clone() owns its scratch memory, so one clone per thread runs without locks.
// A plant may vary with the knot (step_at, linearize_at). The engine knows nothing else
// of a plant; the ankle is one (ankle/dynamics_model.h).
#pragma once

#include <memory>

#include <Eigen/Core>

namespace has::engine {

// The fixed-size vectors and matrices of a problem with NX states and NU controls.
template <int NX, int NU>
struct Dims {
  static_assert(NX > 0 && NU > 0, "the engine works on fixed, positive dimensions");
  using State = Eigen::Matrix<double, NX, 1>;
  using Control = Eigen::Matrix<double, NU, 1>;
  using StateMatrix = Eigen::Matrix<double, NX, NX>;    // d(x+)/dx, V_xx
  using ControlMatrix = Eigen::Matrix<double, NX, NU>;  // d(x+)/du
  using FeedbackGain = Eigen::Matrix<double, NU, NX>;   // L_k, Q_ux
  using ControlHessian = Eigen::Matrix<double, NU, NU>; // Q_uu
};

template <int NX, int NU>
class Plant {
 public:
  using State = typename Dims<NX, NU>::State;
  using Control = typename Dims<NX, NU>::Control;
  using StateMatrix = typename Dims<NX, NU>::StateMatrix;
  using ControlMatrix = typename Dims<NX, NU>::ControlMatrix;

  virtual ~Plant() = default;

  // One step of length dt(). Not const: a plant may use scratch memory.
  virtual State step(const State& x, const Control& u) = 0;

  // A = d(x+)/dx and B = d(x+)/du at (x, u), written into the caller's matrices. The
  // solver has the step itself already (from its rollout), so this does not return it.
  virtual void linearize(const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) = 0;

  virtual double dt() const = 0;

  // The step and Jacobians of knot k (x = x_k, 0 <= k < horizon): the solver calls
  // these, so a time-varying plant (one whose F depends on the knot, e.g. a schedule of
  // modes held fixed per knot) overrides them. A time-invariant plant does not: they
  // forward to step() and linearize().
  virtual State step_at(int k, const State& x, const Control& u) {
    static_cast<void>(k);
    return step(x, u);
  }
  virtual void linearize_at(int k, const State& x, const Control& u, StateMatrix* A, ControlMatrix* B) {
    static_cast<void>(k);
    linearize(x, u, A, B);
  }

  // An independent copy with its own scratch memory, for another thread or start.
  virtual std::unique_ptr<Plant> clone() const = 0;
};

}  // namespace has::engine
