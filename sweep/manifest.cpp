#include "sweep/manifest.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

namespace has::sweep {
namespace {

using Json = nlohmann::ordered_json;

// A manifest is a few kilobytes; anything larger is refused unread.
constexpr std::uintmax_t kMaxManifestBytes = 1 << 20;
// An axis list or range longer than this is a typo, not a study.
constexpr int kMaxAxisValues = 100000;

struct Context {
  std::string source;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw ManifestError(source + ": " + where + ": " + what);
  }
};

void only_keys(const Context& c, const std::string& where, const Json& object,
               std::initializer_list<const char*> keys) {
  if (!object.is_object()) c.fail(where, std::string("expected an object, got ") + object.type_name());
  for (const auto& item : object.items()) {
    const std::string& key = item.key();  // not a structured binding: clang 14 cannot capture one
    if (std::find_if(keys.begin(), keys.end(), [&](const char* k) { return key == k; }) == keys.end()) {
      std::string known;
      for (const char* k : keys) known += std::string(known.empty() ? "" : ", ") + k;
      c.fail(where, "unknown key \"" + key + "\" (known: " + known + ")");
    }
  }
}

double number_at(const Context& c, const std::string& where, const Json& v) {
  if (!v.is_number()) c.fail(where, std::string("expected a number, got ") + v.type_name());
  const double x = v.get<double>();
  if (!std::isfinite(x)) c.fail(where, "not finite");
  return x;
}

int count_at(const Context& c, const std::string& where, const Json& v) {
  if (!v.is_number_integer()) c.fail(where, std::string("expected a whole number, got ") + v.dump());
  const auto n = v.get<std::int64_t>();
  if (n < 1) c.fail(where, "an empty range (count " + std::to_string(n) + ")");
  if (n > kMaxAxisValues) c.fail(where, "more than " + std::to_string(kMaxAxisValues) + " values");
  return static_cast<int>(n);
}

const Json& required(const Context& c, const std::string& where, const Json& object, const char* key) {
  if (!object.contains(key)) c.fail(where, std::string("missing \"") + key + "\"");
  return object.at(key);
}

std::vector<AxisValue> range_values(const Context& c, const std::string& where, const Json& spec, bool log) {
  only_keys(c, where, spec, {"from", "to", "count"});
  const double from = number_at(c, where + " from", required(c, where, spec, "from"));
  const double to = number_at(c, where + " to", required(c, where, spec, "to"));
  const int count = count_at(c, where + " count", required(c, where, spec, "count"));
  if (log && (from <= 0.0 || to <= 0.0)) c.fail(where, "a log range needs from > 0 and to > 0");
  if (count > 1 && from == to) c.fail(where, "an empty range (from == to with count > 1)");
  std::vector<AxisValue> values;
  for (double x : log ? log_range(from, to, count) : linear_range(from, to, count)) values.push_back({false, x, {}});
  return values;
}

GridAxis read_grid_axis(const Context& c, const std::string& name, const Json& spec) {
  const std::string where = "axis \"" + name + "\"";
  if (!spec.is_object() || spec.size() != 1)
    c.fail(where, "expected one of {\"values\": [...]}, {\"linear\": {...}}, {\"log\": {...}}");
  GridAxis axis{name, {}};
  const std::string kind = spec.begin().key();
  const Json& body = spec.begin().value();
  if (kind == "values") {
    if (!body.is_array()) c.fail(where, std::string("\"values\": expected an array, got ") + body.type_name());
    if (body.empty()) c.fail(where, "an empty list of values");
    if (body.size() > static_cast<std::size_t>(kMaxAxisValues)) c.fail(where, "too many values");
    for (const Json& v : body) {
      if (v.is_string()) axis.values.push_back({true, 0.0, v.get<std::string>()});
      else axis.values.push_back({false, number_at(c, where + " value", v), {}});
    }
  } else if (kind == "linear" || kind == "log") {
    axis.values = range_values(c, where + " " + kind, body, kind == "log");
  } else {
    c.fail(where, "unknown kind \"" + kind + "\" (known: values, linear, log)");
  }
  return axis;
}

LatinHypercube read_hypercube(const Context& c, const Json& spec) {
  only_keys(c, "latin_hypercube", spec, {"samples", "seed", "axes"});
  LatinHypercube h;
  h.samples = count_at(c, "latin_hypercube samples", required(c, "latin_hypercube", spec, "samples"));
  const Json& seed = required(c, "latin_hypercube", spec, "seed");
  if (!seed.is_number_unsigned()) c.fail("latin_hypercube seed", "expected a whole number >= 0");
  h.seed = seed.get<std::uint64_t>();
  const Json& axes = required(c, "latin_hypercube", spec, "axes");
  if (!axes.is_object() || axes.empty()) c.fail("latin_hypercube axes", "expected a non-empty object");
  for (const auto& [name, body] : axes.items()) {
    const std::string where = "latin_hypercube axis \"" + name + "\"";
    only_keys(c, where, body, {"from", "to", "log"});
    SampledAxis a{name, number_at(c, where + " from", required(c, where, body, "from")),
                  number_at(c, where + " to", required(c, where, body, "to")), false};
    if (body.contains("log")) {
      if (!body["log"].is_boolean()) c.fail(where + " log", "expected true or false");
      a.log = body["log"].get<bool>();
    }
    if (!(a.from < a.to)) c.fail(where, "an empty range (needs from < to)");
    if (a.log && a.from <= 0.0) c.fail(where, "a log range needs from > 0");
    h.axes.push_back(a);
  }
  return h;
}

std::string read_text(const std::string& path, const std::string& what) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw ManifestError(path + ": cannot read " + what + ": " + error.message());
  if (size > kMaxManifestBytes) throw ManifestError(path + ": " + what + " larger than 1 MiB");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw ManifestError(path + ": cannot read " + what);
  return text.str();
}

}  // namespace

std::string to_string(const AxisValue& v) {
  if (v.is_text) return v.text;
  char buffer[32];
  // The shortest text that reads back exactly, in %g style (0.0003, 140, 1e-05).
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v.number, std::chars_format::general).ptr;
  return std::string(buffer, end);
}

std::vector<double> linear_range(double from, double to, int count) {
  std::vector<double> values(static_cast<std::size_t>(std::max(count, 0)));
  for (int k = 0; k < count; ++k)
    values[k] = count == 1 ? from : k == count - 1 ? to : from + (to - from) * k / (count - 1);
  return values;
}

std::vector<double> log_range(double from, double to, int count) {
  std::vector<double> values(static_cast<std::size_t>(std::max(count, 0)));
  for (int k = 0; k < count; ++k)
    values[k] = count == 1 ? from : k == count - 1 ? to : from * std::pow(to / from, double(k) / (count - 1));
  return values;
}

std::vector<std::vector<double>> latin_hypercube_unit(int samples, int dims, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  std::vector<std::vector<double>> points(samples, std::vector<double>(dims));
  std::vector<int> stratum(samples);
  for (int d = 0; d < dims; ++d) {
    std::iota(stratum.begin(), stratum.end(), 0);
    std::shuffle(stratum.begin(), stratum.end(), random);
    for (int k = 0; k < samples; ++k) points[k][d] = (stratum[k] + jitter(random)) / samples;
  }
  return points;
}

Manifest parse_manifest(const std::string& json_text, const std::string& source_name,
                        const std::string& folder) {
  const Context c{source_name};
  Json root;
  try {
    root = Json::parse(json_text);
  } catch (const Json::exception& e) {
    throw ManifestError(source_name + ": not JSON: " + e.what());
  }
  only_keys(c, "manifest", root, {"base", "axes", "latin_hypercube", "plan"});
  Manifest m;
  m.source = source_name;
  const Json& base = required(c, "manifest", root, "base");
  if (base.is_string()) {
    const std::filesystem::path p(base.get<std::string>());
    m.base_source = (p.is_absolute() ? p : std::filesystem::path(folder) / p).lexically_normal().string();
    m.base_json = read_text(m.base_source, "the base scenario");
  } else if (base.is_object()) {
    m.base_source = source_name + " (base)";
    m.base_json = base.dump();
  } else {
    c.fail("base", "expected a scenario file name or a scenario object");
  }
  if (root.contains("axes")) {
    if (!root["axes"].is_object()) c.fail("axes", "expected an object {NAME: AXIS}");
    for (const auto& [name, spec] : root["axes"].items()) m.grid.push_back(read_grid_axis(c, name, spec));
  }
  if (root.contains("latin_hypercube")) m.hypercube = read_hypercube(c, root["latin_hypercube"]);
  if (m.grid.empty() && m.hypercube.samples == 0) c.fail("manifest", "no axes: give \"axes\" or \"latin_hypercube\"");
  for (const SampledAxis& a : m.hypercube.axes)
    for (const GridAxis& g : m.grid)
      if (a.name == g.name) c.fail("axis \"" + a.name + "\"", "given both in axes and in latin_hypercube");
  if (root.contains("plan")) {
    const Json& plan = root["plan"];
    only_keys(c, "plan", plan, {"single_start", "budget_s"});
    if (plan.contains("single_start")) {
      if (!plan["single_start"].is_boolean()) c.fail("plan single_start", "expected true or false");
      m.plan.single_start = plan["single_start"].get<bool>();
    }
    if (plan.contains("budget_s")) {
      m.plan.budget_s = number_at(c, "plan budget_s", plan["budget_s"]);
      if (m.plan.budget_s < 0.001 || m.plan.budget_s > 86400.0) c.fail("plan budget_s", "outside [0.001, 86400] s");
    }
  }
  return m;
}

Manifest load_manifest(const std::string& path) {
  const std::filesystem::path p(path);
  return parse_manifest(read_text(path, "the manifest"), path, p.parent_path().string());
}

}  // namespace has::sweep
