#include "ankle/mujoco_dynamics.h"

#include "model/actuator_callbacks.h"
#include "model/mjcf_layout.h"

namespace has {
namespace {

// check_ankle_model admits geoms, sites and tendons for display only: no contacts, no
// actuator on a site or tendon, tendons without limit, stiffness, damping or friction
// loss. So the planning copy skips what only the view needs (docs/benchmarks.md):
// collision detection over the display geoms (a third of a step); of the step that
// remained, the tendons' wrap round the pulley (39 %), by an empty path, and placing
// each geom and site (a fifth), by putting it in its body's frame, where placing is a
// copy; and the sensors, which the plan never reads. Sizes and layout stay, so mj_copyModel still
// works. The dynamics read none of it.
void skip_display_work(mjModel* m) {
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_SENSOR;
  for (int t = 0; t < m->ntendon; ++t) m->tendon_num[t] = 0;
  for (int g = 0; g < m->ngeom; ++g) m->geom_sameframe[g] = 1;
  for (int s = 0; s < m->nsite; ++s) m->site_sameframe[s] = 1;
}

}  // namespace

MujocoDynamics::MujocoDynamics(const mjModel* model, double dt) {
  install_actuator_callbacks(model);  // checks the model first
  model_.reset(mj_copyModel(nullptr, model));
  model_->opt.timestep = dt;
  for (int k = 0; k < model_->nu; ++k) model_->actuator_ctrllimited[k] = 0;
  skip_display_work(model_.get());
  data_.reset(mj_makeData(model_.get()));
}

// A copy of a model that was checked and prepared when the first instance was made.
MujocoDynamics::MujocoDynamics(Unchecked, const mjModel* planning_copy)
    : model_(mj_copyModel(nullptr, planning_copy)), data_(mj_makeData(model_.get())) {}

void MujocoDynamics::load(const State& x, const Control& u) {
  write_state(model_.get(), x, data_.get());
  for (int k = 0; k < kControlDim; ++k) data_->ctrl[k] = u[k];
  data_->time = 0.0;
}

State MujocoDynamics::step(const State& x, const Control& u) {
  load(x, u);
  mj_step(model_.get(), data_.get());
  return read_state(model_.get(), data_.get());
}

void MujocoDynamics::linearize(const State& x, const Control& u, StateMatrix* A,
                               ControlMatrix* B) {
  // MuJoCo's matrices are row-major; its state (qpos tangent, qvel, act) is our x.
  Eigen::Matrix<double, kStateDim, kStateDim, Eigen::RowMajor> a;
  Eigen::Matrix<double, kStateDim, kControlDim, Eigen::RowMajor> b;
  load(x, u);
  mjd_transitionFD(model_.get(), data_.get(), 1e-6, 1, a.data(), b.data(), nullptr, nullptr);
  *A = a;
  *B = b;
}

void MujocoDynamics::set_slack(SlackLaw law, double width) {
  for (int id : {kValve1, kValve2}) {
    mjtNum* gain = model_->actuator_gainprm + id * mjNGAIN;
    gain[mjcf::kGainSlackLaw] = law == SlackLaw::kSmooth ? 1.0 : 0.0;
    gain[mjcf::kGainSlackWidth] = width;
  }
}

std::optional<ReferencePlant> MujocoDynamics::reference_plant() const {
  return ReferencePlant{read_plant_parameters(model_.get()), DiscreteScheme::kMujocoEuler, model_->opt.timestep};
}

std::unique_ptr<DynamicsModel> MujocoDynamics::clone_model() const {
  return std::unique_ptr<DynamicsModel>(new MujocoDynamics(Unchecked{}, model_.get()));
}

}  // namespace has
