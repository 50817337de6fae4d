// The optimality benchmark (docs/optimality.md): seeded random scenarios
// (scenario/random_scenario.h), each planned by the default `plan` and certified by
// the independent IPOPT certificate (`certify`, started from the plan and from its own
// starts). A plan's ratio is its cost over the better of the two, both re-rolled on
// the certificate's model, so 1 means the plan is the best known.
//
//   optimality_suite --out DIR [--count 200] [--seed 2011] [--first 0]
//   optimality_suite --out DIR --summarise PART/results.csv ...
//   optimality_suite --out DIR --reference OLD/results.csv ... [--count --first --seed]
//
// writes DIR/cases/NAME.json (each scenario, for `hybrid-studio plan` or `certify`),
// DIR/results.csv (one row per scenario) and DIR/optimality.md (the summary table).
// The second form writes the table of several parts' rows (scripts/optimality.sh runs
// one part per core: IPOPT solves take turns inside a process). The third runs the
// plans only and measures each against the best cost recorded in earlier results
// (the better of that run's plan and certificate): a quick check of a change to the
// search, minutes instead of hours. A plan that beats its record by more than
// kBeatsRecord has left the recorded optimum, and the certificate is run from it (as
// in the first form), since a cheaper optimum may lie past it: 2026-12-24's
// random-2011-165 beat its record by 46 %, and the certificate from it found 5.9 %
// lower still. Other optima neither run found stay unseen.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/certify_problem.h"
#include "app/output_files.h"
#include "scenario/random_scenario.h"
#include "scenario/scenario_json.h"

namespace {

struct Row {
  has::Scenario scenario;
  double plan_cost = 0.0;     // re-rolled on the certificate's model
  double certify_cost = 0.0;  // the certificate's best
  double plan_ms = 0.0;
  double certify_ms = 0.0;
  std::string plan_start, certify_start, termination;
  bool budget = false;
  double ratio() const { return plan_cost / std::min(plan_cost, certify_cost); }
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size())) - (p > 0 ? 1 : 0));
  return v[k];
}

// Fields are split at commas when read back (read_rows): a label with one is refused.
const std::string& csv_field(const std::string& text) {
  if (text.find(',') != std::string::npos) throw std::runtime_error("a comma in the results field \"" + text + "\"");
  return text;
}

std::string csv_row(const Row& r) {
  std::ostringstream out;
  const has::Scenario& s = r.scenario;
  out << csv_field(s.name) << ',' << has::to_string(s.actuators) << ',' << (s.slack == has::SlackLaw::kHard ? "hard" : "smooth")
      << ',' << has::to_string(s.backend) << ',' << has::to_string(s.scheme) << ',' << has::format_double(s.horizon_s)
      << ',' << has::format_double(s.dt) << ',' << has::format_double(r.plan_cost) << ','
      << has::format_double(r.certify_cost) << ',' << has::format_double(r.ratio()) << ','
      << has::format_double(r.plan_ms) << ',' << has::format_double(r.certify_ms) << ',' << csv_field(r.plan_start)
      << ',' << csv_field(r.certify_start) << ',' << csv_field(r.termination) << '\n';
  return out.str();
}

std::string summary_markdown(const std::vector<Row>& rows, std::uint64_t seed) {
  std::vector<double> ratios;
  for (const Row& r : rows) ratios.push_back(r.ratio());
  const auto within = [&](double tolerance) {
    return std::count_if(ratios.begin(), ratios.end(), [&](double x) { return x <= 1.0 + tolerance; });
  };
  char text[512];
  std::string md = "| scenarios (seed " + std::to_string(seed) + ") | within 0.1 % | within 1 % | median ratio | worst ratio |\n|---|---|---|---|---|\n";
  std::snprintf(text, sizeof text, "| %zu | %ld (%.1f %%) | %ld (%.1f %%) | %.5f | %.4f |\n\n", rows.size(), within(1e-3),
                100.0 * within(1e-3) / rows.size(), within(1e-2), 100.0 * within(1e-2) / rows.size(),
                percentile(ratios, 0.5), percentile(ratios, 1.0));
  md += text;
  md += "| back-end | scenarios | plan p50 | plan p95 | plan max | certify p50 | certify max |\n|---|---|---|---|---|---|---|\n";
  for (has::Backend b : {has::Backend::kAnalytic, has::Backend::kMujoco}) {
    std::vector<double> plan, cert;
    for (const Row& r : rows) {
      if (r.scenario.backend != b) continue;
      plan.push_back(r.plan_ms);
      cert.push_back(r.certify_ms);
    }
    if (plan.empty()) continue;
    std::snprintf(text, sizeof text, "| %s | %zu | %.0f ms | %.0f ms | %.0f ms | %.0f ms | %.0f ms |\n",
                  std::string(has::to_string(b)).c_str(), plan.size(), percentile(plan, 0.5), percentile(plan, 0.95),
                  percentile(plan, 1.0), percentile(cert, 0.5), percentile(cert, 1.0));
    md += text;
  }
  md += "\nWorst ten:\n\n| scenario | actuators | slack | horizon | plan cost | best known | ratio |\n|---|---|---|---|---|---|---|\n";
  std::vector<Row> sorted = rows;
  std::sort(sorted.begin(), sorted.end(), [](const Row& a, const Row& b) { return a.ratio() > b.ratio(); });
  for (std::size_t k = 0; k < std::min<std::size_t>(10, sorted.size()); ++k) {
    const Row& r = sorted[k];
    std::snprintf(text, sizeof text, "| %s | %s | %s | %.2f s | %.6g | %.6g | %.4f |\n", r.scenario.name.c_str(),
                  std::string(has::to_string(r.scenario.actuators)).c_str(),
                  r.scenario.slack == has::SlackLaw::kHard ? "hard" : "smooth", r.scenario.horizon_s, r.plan_cost,
                  std::min(r.plan_cost, r.certify_cost), r.ratio());
    md += text;
  }
  return md;
}

}  // namespace

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

// The rows of results.csv files, with the fields the summary reads.
std::vector<Row> read_rows(const std::vector<std::string>& files) {
  std::vector<Row> rows;
  for (const std::string& file : files) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      const std::vector<std::string> f = split(line);
      if (f.size() < 15) throw std::runtime_error(file + ": a row with " + std::to_string(f.size()) + " fields");
      Row r;
      r.scenario.name = f[0];
      r.scenario.actuators = *has::actuator_set_from_string(f[1]);
      r.scenario.slack = f[2] == "hard" ? has::SlackLaw::kHard : has::SlackLaw::kSmooth;
      r.scenario.backend = f[3] == "mujoco" ? has::Backend::kMujoco : has::Backend::kAnalytic;
      r.scenario.horizon_s = std::stod(f[5]);
      r.plan_cost = std::stod(f[7]);
      r.certify_cost = std::stod(f[8]);
      r.plan_ms = std::stod(f[10]);
      r.certify_ms = std::stod(f[11]);
      r.plan_start = f[12];
      r.certify_start = f[13];
      r.termination = f[14];
      rows.push_back(r);
    }
  }
  return rows;
}

// The plan and the certificate of one scenario.
Row certified(const has::Scenario& scenario, const mjModel* m) {
  Row row;
  row.scenario = scenario;
  const has::CertifyOutcome o = has::run_certify(scenario, m);
  row.plan_cost = o.certificate.ilqg_cost;
  row.certify_cost = o.certificate.best_cost;
  row.plan_ms = o.plan_ms;
  row.certify_ms = o.certify_ms;
  row.plan_start = o.plan.result.best_start;
  row.certify_start = o.certificate.best_start;
  row.termination = std::string(has::to_string(o.plan.result.best.termination));
  return row;
}

// The best cost recorded for each scenario in earlier results: min(plan, certificate).
std::map<std::string, double> recorded_best(const std::vector<std::string>& files) {
  std::map<std::string, double> best;
  for (const Row& r : read_rows(files)) {
    // A scenario in several files (runs at different commits) keeps its cheapest.
    const double cost = std::min(r.plan_cost, r.certify_cost);
    const auto [it, added] = best.emplace(r.scenario.name, cost);
    if (!added) it->second = std::min(it->second, cost);
  }
  return best;
}

// A plan this much (relative) below its record found another optimum; less is the
// recorded one reached again to its last digits (the table judges at 1e-3).
constexpr double kBeatsRecord = 1e-6;

// The plan alone, its cost re-rolled on the certificate's model, against `best`; when
// it beats the record by more than kBeatsRecord, against the certificate from it too.
Row plan_against_record(const has::Scenario& scenario, const mjModel* m, const std::map<std::string, double>& best) {
  const auto found = best.find(scenario.name);
  if (found == best.end()) throw std::runtime_error("no recorded cost for " + scenario.name);
  Row row;
  row.scenario = scenario;
  const auto begin = std::chrono::steady_clock::now();
  const has::PlanOutcome plan = has::run_plan(scenario, m);
  row.plan_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  const has::TranscriptionProblem problem = has::make_transcription_problem(scenario, m);
  const std::vector<has::Control>& u = plan.result.best.plan.controls;
  row.plan_cost = has::transcription_cost(problem, has::roll_out(problem, problem.plant, u), u);
  row.certify_cost = found->second;
  row.plan_start = plan.result.best_start;
  row.certify_start = "recorded";
  if (row.plan_cost < (1.0 - kBeatsRecord) * found->second) {
    const auto certify_begin = std::chrono::steady_clock::now();
    const has::CertifyResult c = has::certify(problem, &u);
    row.certify_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - certify_begin).count();
    if (c.best_cost < row.certify_cost) {
      row.certify_cost = c.best_cost;
      row.certify_start = "certified from the plan: " + c.best_start;
    }
  }
  row.termination = std::string(has::to_string(plan.result.best.termination));
  return row;
}

int main(int argc, char** argv) {
  CLI::App app{"The optimality benchmark: default plans against the IPOPT certificate on random scenarios"};
  std::string out;
  int count = 200, first = 0;
  std::uint64_t seed = 2011;
  app.add_option("--out", out, "Output folder")->required();
  app.add_option("--count", count, "Number of scenarios")->check(CLI::Range(1, 100000));
  app.add_option("--first", first, "Index of the first scenario")->check(CLI::Range(0, 100000));
  app.add_option("--seed", seed, "Suite seed");
  std::vector<std::string> parts;
  app.add_option("--summarise", parts, "Write the table of these results.csv files instead of running");
  std::vector<std::string> references;
  app.add_option("--reference", references, "Plan only, against the best costs recorded in these results.csv files")
      ->excludes("--summarise");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!parts.empty()) {
      has::ensure_output_folder(out);
      const std::string md = summary_markdown(read_rows(parts), seed);
      has::write_file_atomically(out + "/optimality.md", md);
      std::printf("%s", md.c_str());
      return 0;
    }
    has::ensure_output_folder(out + "/cases");
    const has::ModelPtr m = has::load_ankle_model(has::default_model_path());
    const std::map<std::string, double> best = recorded_best(references);
    std::vector<Row> rows;
    std::string csv = "scenario,actuators,slack,backend,scheme,horizon_s,dt,plan_cost,best_certify_cost,ratio,plan_ms,certify_ms,plan_start,certify_start,plan_termination\n";
    for (int k = first; k < first + count; ++k) {
      const has::Scenario scenario = has::random_scenario(seed, k);
      has::save_scenario(scenario, out + "/cases/" + scenario.name + ".json");
      const Row row = references.empty() ? certified(scenario, m.get()) : plan_against_record(scenario, m.get(), best);
      rows.push_back(row);
      csv += csv_row(row);
      std::printf("%s %-9s ratio %.5f  plan %.6g (%s, %.0f ms)  certify %.6g (%s, %.0f ms)\n", row.scenario.name.c_str(),
                  std::string(has::to_string(row.scenario.actuators)).c_str(), row.ratio(), row.plan_cost,
                  row.plan_start.c_str(), row.plan_ms, row.certify_cost, row.certify_start.c_str(), row.certify_ms);
      std::fflush(stdout);
    }
    has::write_file_atomically(out + "/results.csv", csv);
    const std::string md = summary_markdown(rows, seed);
    has::write_file_atomically(out + "/optimality.md", md);
    std::printf("\n%s", md.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "optimality_suite: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
