#include "scenario/run_settings.h"

#include <bit>
#include <cmath>
#include <cstdint>

namespace has {
namespace {

std::string field(const std::string& name) { return "field \"" + name + "\": "; }

bool whole_even_in(int v, int lo, int hi) { return v >= lo && v <= hi && v % 2 == 0; }

// Simulated time: an hour, as duration_s (the history of a run is kept in memory).
constexpr double kMaxSimulated = 3600.0;
constexpr int kMaxReplanEvery = 100000;  // a plan has at most 1e5 steps (scenario.cpp)

std::string check_disturbance(const Disturbance& d) {
  if (!std::isfinite(d.time_s) || d.time_s < 0.0 || d.time_s > kMaxSimulated)
    return field("disturbance") + "time_s must be in [0, 3600] s";
  if (!std::isfinite(d.torque)) return field("disturbance") + "torque must be finite";
  if (!std::isfinite(d.duration_s) || !(d.duration_s > 0.0) || d.duration_s > kMaxSimulated)
    return field("disturbance") + "duration_s must be in (0, 3600] s";
  return {};
}

std::string check_plant(const std::vector<std::pair<std::string, double>>& plant) {
  PlantParameters probe = paper_parameters();
  for (const auto& [name, value] : plant) {
    double* slot = parameter_by_name(probe, name);
    if (!slot) return field("plant") + "unknown parameter \"" + name + "\"";
    if (!std::isfinite(value) && name != "tau_m_max") return field("plant") + name + " is not finite";
    *slot = value;
  }
  const std::string problem = check_plant_parameters(probe);
  return problem.empty() ? std::string() : field("plant") + problem;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

PlantParameters simulated_plant(const PlantParameters& base, const RunSettings& run) {
  PlantParameters p = base;
  for (const auto& [name, value] : run.plant) {
    if (double* slot = parameter_by_name(p, name)) *slot = value;
  }
  return p;
}

ClosedLoopSettings closed_loop_settings(const RunSettings& run, const PlantParameters& base,
                                        double duration_s) {
  ClosedLoopSettings settings;
  settings.mode = run.mode;
  settings.duration_s = duration_s;
  settings.replan_every = run.replan_every;
  settings.disturbance = run.disturbance;
  settings.plant = simulated_plant(base, run);
  return settings;
}

std::string check_run_settings(const RunSettings& run) {
  if (!std::isfinite(run.duration_s) || !(run.duration_s > 0.0) || run.duration_s > kMaxSimulated)
    return field("duration_s") + "must be in (0, 3600] seconds";
  if (run.replan_every < 1 || run.replan_every > kMaxReplanEvery)
    return field("replan_every") + "must be in [1, 100000] control steps";
  if (std::string problem = check_disturbance(run.disturbance); !problem.empty()) return problem;
  if (std::string problem = check_plant(run.plant); !problem.empty()) return problem;
  if (!whole_even_in(run.width, 16, 1920)) return field("width") + "must be even, in [16, 1920]";
  if (!whole_even_in(run.height, 16, 1080)) return field("height") + "must be even, in [16, 1080]";
  // A frame at least every second; 240 is the fastest common camera.
  if (!std::isfinite(run.fps) || !(run.fps >= 1.0) || run.fps > 240.0)
    return field("fps") + "must be in [1, 240] frames per second";
  if (!std::isfinite(run.time_s) || run.time_s < 0.0 || run.time_s > run.duration_s)
    return field("time_s") + "must be in [0, duration_s] (duration_s at most 3600 s)";
  return {};
}

bool same_run_settings(const RunSettings& a, const RunSettings& b) {
  if (a.plant.size() != b.plant.size()) return false;
  for (size_t k = 0; k < a.plant.size(); ++k) {
    if (a.plant[k].first != b.plant[k].first || !same_bits(a.plant[k].second, b.plant[k].second)) return false;
  }
  const Disturbance &p = a.disturbance, &q = b.disturbance;
  return a.mode == b.mode && same_bits(a.duration_s, b.duration_s) &&
         a.replan_every == b.replan_every && p.kind == q.kind && same_bits(p.time_s, q.time_s) &&
         same_bits(p.torque, q.torque) && same_bits(p.duration_s, q.duration_s) &&
         a.width == b.width && a.height == b.height && same_bits(a.fps, b.fps) &&
         same_bits(a.time_s, b.time_s);
}

}  // namespace has
