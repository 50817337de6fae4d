#include "app/tracking_study.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "analysis/band_power.h"
#include "analysis/spectrum.h"
#include "app/figure_command.h"
#include "app/output_files.h"
#include "app/plan_files.h"
#include "app/plan_spectra.h"
#include "app/tracking_study_figure.h"
#include "model/ankle_model.h"

namespace has {
namespace {

std::string format(const char* pattern, double v) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, v);
  return text;
}

std::string share_text(const std::optional<double>& share) {
  return share ? format("%.3f", *share) : std::string("-");
}

std::string run_name(double frequency_hz, ActuatorSet set) {
  return "sine_" + format("%.3f", frequency_hz) + "Hz_" + std::string(to_string(set));
}

// The motor's share of the power in [f_begin, f_end) (analysis/band_power.h).
std::optional<double> share_in_band(const analysis::TorqueSpectra& spectra, double f_begin, double f_end) {
  return analysis::band_powers(spectra, {f_begin, f_end}).front().motor_share;
}

// Under the rectangular window bin 0 holds exactly the mean's square and the other
// bins together the variance (Parseval), so the band above half the first bin is the
// varying torque with the static torque left out.
std::optional<double> varying_share(const TorqueSeries& torques, double dt) {
  const analysis::TorqueSpectra s =
      analysis::torque_spectra(torques.tau_a, torques.tau_m, dt, analysis::Window::rectangular);
  const double df = s.frequency[1];
  return share_in_band(s, 0.5 * df, s.frequency.back() + df);
}

double own_starts_cost(const PlanResult& result) {
  double best = std::numeric_limits<double>::infinity();
  for (const StartReport& s : result.starts) {
    const bool warm = s.label.rfind("from ", 0) == 0;
    if (!warm && s.termination != IlqgTermination::kNonFiniteStart && std::isfinite(s.cost))
      best = std::min(best, s.cost);
  }
  return best;
}

// The RMS error over the knots of the horizon's last period, N - P .. N (P steps a
// period): the tracking once the start from rest is behind.
double last_period_rms(const PlanOutcome& plan, double frequency_hz) {
  const std::vector<State>& states = plan.result.best.plan.states;
  const int n = static_cast<int>(states.size()) - 1;
  const int period = std::min(n, static_cast<int>(std::lround(1.0 / (frequency_hz * plan.scenario.dt))));
  double sum = 0.0;
  for (int k = n - period; k <= n; ++k) {
    const double e = states[k][kTheta] - plan.problem.cost.reference(k)[kTheta];
    sum += e * e;
  }
  return std::sqrt(sum / (period + 1));
}

TrackingStudyRun measure(double frequency_hz, ActuatorSet set, PlanOutcome&& plan) {
  TrackingStudyRun run;
  run.frequency_hz = frequency_hz;
  run.set = set;
  run.name = run_name(frequency_hz, set);
  run.plan = std::move(plan);
  const std::vector<State>& states = run.plan.result.best.plan.states;
  const double dt = run.plan.scenario.dt;
  run.rms_theta = tracking_rms(run.plan.problem, states, kTheta);
  run.rms_theta_last_period = last_period_rms(run.plan, frequency_hz);
  const PlanSpectra spectra = outcome_spectra(run.plan);
  run.motor_share_at_f = share_in_band(spectra.spectra, frequency_hz / std::sqrt(2.0), frequency_hz * std::sqrt(2.0));
  run.motor_share_varying = varying_share(torque_series(states, run.plan.parameters), dt);
  run.own_starts_cost = own_starts_cost(run.plan.result);
  return run;
}

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

nlohmann::json study_json(const TrackingStudyConfig& c, const std::vector<TrackingStudyRun>& runs) {
  nlohmann::json rows = nlohmann::json::array();
  for (const TrackingStudyRun& r : runs) {
    const ControlTotals totals = control_totals(r.plan.result.best.plan.controls);
    rows.push_back({{"frequency_hz", r.frequency_hz},
                    {"set", std::string(to_string(r.set))},
                    {"folder", r.name},
                    {"horizon_s", r.plan.scenario.horizon_s},
                    {"cost", r.plan.result.best.cost},
                    {"own_starts_cost", r.own_starts_cost},
                    {"rms_theta_rad", r.rms_theta},
                    {"rms_theta_last_period_rad", r.rms_theta_last_period},
                    {"motor_share_at_f", optional_json(r.motor_share_at_f)},
                    {"motor_share_varying", optional_json(r.motor_share_varying)},
                    {"Um", totals.Um},
                    {"Ua", totals.Ua},
                    {"best_start", r.plan.result.best_start},
                    {"solve_ms", r.plan.result.total_ms}});
  }
  return {{"amplitude_rad", c.amplitude}, {"offset_rad", c.offset}, {"periods", c.periods},
          {"min_horizon_s", c.min_horizon_s}, {"weight_theta", c.weight_theta}, {"dt", c.dt},
          {"runs", rows}};
}

const TrackingStudyRun* find_run(const std::vector<TrackingStudyRun>& runs, double f, ActuatorSet set) {
  for (const TrackingStudyRun& r : runs)
    if (r.frequency_hz == f && r.set == set) return &r;
  return nullptr;
}

// Per frequency: the hybrid against the better of the two single sets.
void hybrid_table(const TrackingStudyConfig& c, const std::vector<TrackingStudyRun>& runs, std::ostringstream& md) {
  md << "\n## The hybrid against the better single set\n\n"
     << "| f [Hz] | hybrid cost | best single cost (set) | hybrid / best single | hybrid RMS [rad] | "
        "best single RMS [rad] (set) |\n|---|---|---|---|---|---|\n";
  for (double f : c.frequencies_hz) {
    const TrackingStudyRun* hybrid = find_run(runs, f, ActuatorSet::kHybrid);
    const TrackingStudyRun* cheap = nullptr;
    const TrackingStudyRun* close = nullptr;
    for (ActuatorSet set : {ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly}) {
      const TrackingStudyRun* r = find_run(runs, f, set);
      if (!r) continue;
      if (!cheap || r->plan.result.best.cost < cheap->plan.result.best.cost) cheap = r;
      if (!close || r->rms_theta < close->rms_theta) close = r;
    }
    if (!hybrid || !cheap) continue;
    const double hybrid_cost = hybrid->plan.result.best.cost, single_cost = cheap->plan.result.best.cost;
    md << "| " << format("%.3f", f) << " | " << format("%.4g", hybrid_cost) << " | " << format("%.4g", single_cost)
       << " (" << to_string(cheap->set) << ") | " << format("%.4f", hybrid_cost / single_cost) << " | "
       << format("%.4f", hybrid->rms_theta) << " | " << format("%.4f", close->rms_theta) << " ("
       << to_string(close->set) << ") |\n";
  }
}

}  // namespace

TrackingStudyConfig default_tracking_study() {
  TrackingStudyConfig c;
  for (int k = 0; k < 7; ++k) c.frequencies_hz.push_back(0.2 * std::pow(25.0, k / 6.0));
  c.sets = {ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly, ActuatorSet::kHybrid};
  return c;
}

Scenario tracking_study_scenario(const TrackingStudyConfig& c, double frequency_hz, ActuatorSet set,
                                 const PlantParameters& p) {
  Scenario s;
  s.name = run_name(frequency_hz, set);
  s.x0 = (State() << c.offset, 0.0, 0.0, 0.0, p.vc / p.Rm).finished();
  s.x_des = s.x0;
  s.Wx = State::Zero();
  s.Wu = kDefaultWu;
  s.Wx_run = (State() << c.weight_theta, 0.0, 0.0, 0.0, 0.0).finished();
  s.reference.kind = ReferenceKind::kSine;
  s.reference.amplitude = c.amplitude;
  s.reference.frequency_hz = frequency_hz;
  s.reference.offset = c.offset;
  s.dt = c.dt;
  // Rounded up (less a hair of round-off) so that the horizon never falls short of the periods.
  const double steps = std::ceil(std::max(c.periods / frequency_hz, c.min_horizon_s) / c.dt - 1e-9);
  s.horizon_s = steps * c.dt;
  s.actuators = set;
  s.slack = SlackLaw::kHard;
  s.backend = Backend::kAnalytic;
  s.scheme = DiscreteScheme::kExplicitEuler;
  if (const std::string problem = check_scenario(s); !problem.empty())
    throw std::invalid_argument("tracking study at " + format("%.3f", frequency_hz) + " Hz: " + problem);
  return s;
}

std::vector<TrackingStudyRun> run_tracking_study(const TrackingStudyConfig& c, const mjModel* m,
                                                 std::ostream& log) {
  const PlantParameters parameters = read_plant_parameters(m);
  std::vector<TrackingStudyRun> runs;
  for (double f : c.frequencies_hz) {
    for (ActuatorSet set : c.sets) {
      const Scenario s = tracking_study_scenario(c, f, set, parameters);
      if (const std::string problem = check_scenario_with_model(s, m); !problem.empty())
        throw std::invalid_argument("tracking study, " + s.name + ": " + problem);
      runs.push_back(measure(f, set, run_plan(s, m)));
      const TrackingStudyRun& r = runs.back();
      log << "  " << r.name << ": cost " << format("%.4g", r.plan.result.best.cost) << ", RMS "
          << format("%.4f", r.rms_theta) << " rad, motor share at f " << share_text(r.motor_share_at_f) << ", "
          << format("%.0f", r.plan.result.total_ms) << " ms\n";
    }
  }
  return runs;
}

std::string tracking_study_markdown(const TrackingStudyConfig& c, const std::vector<TrackingStudyRun>& runs) {
  std::ostringstream md;
  md << "# The tracking study: sines from " << format("%g", c.frequencies_hz.front()) << " to "
     << format("%g", c.frequencies_hz.back()) << " Hz\n\n"
     << "theta_r = " << format("%g", c.offset) << " + " << format("%g", c.amplitude)
     << " sin(2 pi f t) rad from rest at theta_r(0); Wx_run = (" << format("%g", c.weight_theta)
     << ", 0, 0, 0, 0), Wu = (0.1, 0.1, 0.0001), Wx = 0; dt " << format("%g", c.dt) << " s; horizon max("
     << format("%g", c.periods) << " periods, " << format("%g", c.min_horizon_s)
     << " s, rounded up to a step); the default plan. Not moving at all scores an RMS of about A / sqrt 2 = "
     << format("%.3f", c.amplitude / std::sqrt(2.0)) << " rad.\n\n"
     << "| f [Hz] | horizon [s] | set | RMS error [rad] | RMS, last period [rad] | motor share at f | "
        "motor share of the varying torque | cost | Um | Ua | best start |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const TrackingStudyRun& r : runs) {
    const ControlTotals t = control_totals(r.plan.result.best.plan.controls);
    md << "| " << format("%.3f", r.frequency_hz) << " | " << format("%.2f", r.plan.scenario.horizon_s) << " | "
       << to_string(r.set) << " | " << format("%.4f", r.rms_theta) << " | " << format("%.4f", r.rms_theta_last_period)
       << " | " << share_text(r.motor_share_at_f)
       << " | " << share_text(r.motor_share_varying) << " | " << format("%.4g", r.plan.result.best.cost) << " | "
       << format("%.1f", t.Um) << " | " << format("%.1f", t.Ua) << " | " << r.plan.result.best_start << " |\n";
  }
  hybrid_table(c, runs, md);
  md << "\nMotor share at f: tau_m's share of the torque power in [f / sqrt 2, f sqrt 2) of the plan's "
        "spectra (Hann). Of the varying torque: its share of the variance (rectangular window, bin 0 left "
        "out). '-': no power in the band.\n";
  return md.str();
}

void write_tracking_study(const TrackingStudyConfig& c, const std::vector<TrackingStudyRun>& runs,
                          const std::string& folder) {
  ensure_output_folder(folder);
  for (const TrackingStudyRun& r : runs) {
    const std::string plan_folder = folder + "/" + r.name;
    write_plan_files(r.plan, plan_folder);
    // Drawn from the written files, as `hybrid-studio figure` draws them.
    if (r.set == ActuatorSet::kHybrid) draw_plan_figure(plan_folder, "");
  }
  write_file_atomically(folder + "/tracking_study.json", study_json(c, runs).dump(2) + "\n");
  write_file_atomically(folder + "/tracking_study.md", tracking_study_markdown(c, runs));
  write_tracking_study_figure(runs, c.amplitude, folder + "/tracking_study.png");
}

void reproduce_tracking_study(const TrackingStudyConfig& config, const std::string& folder, std::ostream& log) {
  ensure_output_folder(folder);
  const ModelPtr m = load_scenario_model(paper_case(1));
  log << "planning the tracking study: " << config.frequencies_hz.size() << " frequencies, " << config.sets.size()
      << " actuator sets\n";
  const std::vector<TrackingStudyRun> runs = run_tracking_study(config, m.get(), log);
  write_tracking_study(config, runs, folder);
  log << "wrote " << folder << "/tracking_study.md, tracking_study.png, tracking_study.json\n";
}

}  // namespace has
