#include "app/certify_command.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/output_files.h"
#include "app/plan_files.h"
#include "scenario/scenario_json.h"

namespace has {
namespace {

nlohmann::json starts_json(const CertifyResult& certificate) {
  nlohmann::json starts = nlohmann::json::array();
  for (const CertifyStart& s : certificate.starts) {
    starts.push_back({{"start", s.label},
                      {"cost", s.cost},
                      {"stage", s.kept_stage},
                      {"ipopt_objective", s.ipopt_objective},
                      {"status", s.status},
                      {"iterations", s.iterations},
                      {"ms", s.ms}});
  }
  return starts;
}

}  // namespace

std::string certify_summary_json(const CertifyOutcome& outcome) {
  const CertifyResult& c = outcome.certificate;
  nlohmann::json final_state = nlohmann::json::array();
  for (int k = 0; k < kStateDim; ++k) final_state.push_back(c.states.back()[k]);
  const nlohmann::json summary = {
      {"best_cost", c.best_cost},
      {"best_start", c.best_start},
      {"ilqg_cost", c.ilqg_cost},
      {"ilqg_reported_cost", outcome.plan.result.best.cost},
      {"gap", certificate_gap(c)},
      {"kkt",
       {{"primal_infeasibility", c.kkt.primal_infeasibility},
        {"dual_infeasibility", c.kkt.dual_infeasibility},
        {"complementarity", c.kkt.complementarity},
        {"projected_gradient", c.projected_gradient},
        {"stage", c.kkt_stage}}},
      {"max_constraint_violation", c.max_constraint_violation},
      {"final_state", final_state},
      {"starts", starts_json(c)},
      {"certify_ms", outcome.certify_ms},
      {"plan_ms", outcome.plan_ms},
      {"model", std::string(certificate_model_name(outcome.problem))},
      {"settings", nlohmann::json::parse(scenario_to_json(outcome.plan.scenario))}};
  return summary.dump(2) + "\n";
}

std::string certify_trajectory_csv(const CertifyOutcome& outcome) {
  return planned_trajectory_csv(outcome.certificate.states, outcome.certificate.controls,
                                outcome.problem.dt, outcome.problem.plant);
}

void write_certify_files(const CertifyOutcome& outcome, const std::string& folder) {
  ensure_output_folder(folder);
  write_file_atomically(folder + "/summary.json", certify_summary_json(outcome));
  write_file_atomically(folder + "/trajectory.csv", certify_trajectory_csv(outcome));
}

void certify_scenario_file(const std::string& scenario_path, const std::string& folder,
                           bool single_start, std::ostream& out) {
  const Scenario scenario = load_scenario(scenario_path);
  if (is_tracking(scenario)) {
    throw ScenarioError(scenario_path + ": field \"" +
                        (scenario.reference.kind != ReferenceKind::kConstant ? "reference" : "Wx_run") +
                        "\": the certificate states eq. (19) without a running state term, so it "
                        "cannot certify a tracking plan (hybrid-studio plan plans one)");
  }
  ensure_output_folder(folder);  // before the solves, so a bad folder fails at once
  const ModelPtr m = load_scenario_model(scenario);
  EscapeOptions escape;
  escape.enabled = !single_start;
  const CertifyOutcome outcome = run_certify(scenario, m.get(), escape);
  write_certify_files(outcome, folder);
  const CertifyResult& c = outcome.certificate;
  char line[256];
  std::snprintf(line, sizeof line, "best cost %.6g (start: %s)  ILQG %.6g  gap %+.3g  %.0f ms\n",
                c.best_cost, c.best_start.c_str(), c.ilqg_cost, certificate_gap(c),
                outcome.certify_ms);
  out << line << "wrote " << folder << "\n";
}

}  // namespace has
