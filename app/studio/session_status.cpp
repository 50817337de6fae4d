#include "app/studio/session_status.h"

#include "ankle/trajectory.h"
#include "scenario/scenario_json.h"

namespace has::studio {
namespace {

using nlohmann::json;

template <int N>
json vector_json(const Eigen::Matrix<double, N, 1>& v) {
  json a = json::array();
  for (int k = 0; k < N; ++k) a.push_back(v[k]);
  return a;
}

json plan_json(const PublishedPlan& p) {
  const IlqgResult& best = p.result.best;
  const ControlTotals totals = control_totals(best.plan.controls);
  return {{"request_id", p.request_id},
          {"actuators", std::string(to_string(p.request.problem.actuators))},
          {"cost", best.cost},
          {"iterations", best.iterations},
          {"termination", std::string(to_string(best.termination))},
          {"converged", is_converged(best.termination)},
          {"solve_ms", best.solve_ms},
          {"total_ms", p.result.total_ms},
          {"best_start", p.result.best_start},
          {"starts", p.result.starts.size()},
          {"horizon", best.plan.horizon()},
          {"Um", totals.Um},
          {"Ua", totals.Ua},
          {"x0", vector_json(p.request.problem.x0)},
          {"final_state", best.plan.states.empty() ? json() : vector_json(best.plan.states.back())}};
}

json run_json(const StudioSession& s) {
  const LiveSimulation& sim = s.sim();
  json run = {{"started", sim.started()},
              {"paused", s.paused},
              {"loop", s.loop},
              {"speed", s.speed}};
  if (!sim.started()) return run;
  const MpcStats& mpc = sim.mpc_stats();
  run["mode"] = std::string(to_string(sim.setup().mode));
  run["time"] = sim.time();
  run["step"] = sim.step_index();
  run["state"] = vector_json(sim.state());
  run["plan_request_id"] = sim.setup().plan->request_id;
  run["mpc"] = {{"replans", mpc.replans},
                {"requests", mpc.requests},
                {"last_solve_ms", mpc.last_solve_ms},
                {"mean_solve_ms", mpc.mean_solve_ms},
                {"max_solve_ms", mpc.max_solve_ms}};
  return run;
}

}  // namespace

json session_status(const StudioSession& s) {
  const PlannerOptions& o = s.planner_options();
  json status;
  status["settings"] = json::parse(scenario_to_json(s.settings()));
  status["model"] = s.model_path();
  status["error"] = s.error();
  status["message"] = s.message();
  status["planner"] = {{"escape", o.escape},
                       {"max_iterations", o.max_iterations},
                       {"auto_replan", o.auto_replan},
                       {"plan_with_plant", o.plan_with_plant},
                       {"pending", s.plan_pending()},
                       {"stale", s.plan_stale()},
                       {"submitted_id", s.submitted_id()}};
  status["plan"] = s.plan() ? plan_json(*s.plan()) : json();
  status["run"] = run_json(s);
  json comparison = json::array();
  for (int i = 0; i < 3; ++i) {
    json entry = {{"actuators", std::string(to_string(Comparison::kSets[i]))}};
    if (const auto p = s.comparison().plan(i)) entry["plan"] = plan_json(*p);
    comparison.push_back(entry);
  }
  status["comparison"] = {{"overlay", s.overlay_sets},
                          {"requested", s.comparison().requested()},
                          {"complete", s.comparison().complete()},
                          {"rounds", s.comparison_rounds()},
                          {"sets", comparison}};
  return status;
}

}  // namespace has::studio
