#include "sweep/expand.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "app/planning.h"
#include "model/ankle_model.h"
#include "scenario/scenario_json.h"

namespace has::sweep {
namespace {

using Json = nlohmann::ordered_json;

bool is_table_parameter(const std::string& name) {
  for (std::string_view p : parameter_names())
    if (p == name) return true;
  return false;
}

Json json_of(const AxisValue& v) { return v.is_text ? Json(v.text) : Json(v.number); }

// A vector element "key[digits]" (key an identifier), split; nullopt for any other name.
// Parsed by hand: std::regex trips GCC 12's -Wmaybe-uninitialized under the sanitizers.
struct VectorElement {
  std::string key, index_text;
  std::size_t index = 0;
};
std::optional<VectorElement> vector_element(const std::string& name) {
  const std::size_t open = name.find('[');
  if (open == 0 || open == std::string::npos || name.back() != ']') return std::nullopt;
  VectorElement e{name.substr(0, open), name.substr(open + 1, name.size() - open - 2), 0};
  auto identifier = [](char c, bool first) {
    return c == '_' || std::isalpha(static_cast<unsigned char>(c)) ||
           (!first && std::isdigit(static_cast<unsigned char>(c)));
  };
  for (std::size_t i = 0; i < e.key.size(); ++i)
    if (!identifier(e.key[i], i == 0)) return std::nullopt;
  if (e.index_text.empty()) return std::nullopt;
  for (char c : e.index_text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
  // Longer than 9 digits is past any vector of a scenario: kept out of range, not parsed.
  e.index = e.index_text.size() > 9 ? SIZE_MAX : std::stoul(e.index_text);
  return e;
}

// Sets axis `name` to `value` in the scenario JSON `s`; empty, or why the name is not
// one a scenario has (the value itself is judged by the scenario parser).
std::string set_axis(Json& s, const std::string& name, const AxisValue& value) {
  if (const std::optional<VectorElement> element = vector_element(name)) {
    const std::string& key = element->key;
    if (!s.contains(key) || !s[key].is_array()) return "\"" + key + "\" is not a vector of the scenario";
    const std::size_t index = element->index;
    if (index >= s[key].size())
      return "index " + element->index_text + " outside \"" + key + "\" (size " + std::to_string(s[key].size()) + ")";
    s[key][index] = json_of(value);
    return {};
  }
  if (const auto dot = name.find('.'); dot != std::string::npos) {
    const std::string group = name.substr(0, dot), field = name.substr(dot + 1);
    if (group == "plant") {
      if (!is_table_parameter(field)) return "\"" + field + "\" is not a Table I parameter";
      s["plant"][field] = json_of(value);
      return {};
    }
    if (group == "disturbance" &&
        (field == "kind" || field == "time_s" || field == "torque" || field == "duration_s")) {
      s["disturbance"][field] = json_of(value);
      return {};
    }
    return "not a scenario key";
  }
  if (name == "name" || name == "model" || name == "plant" || name == "disturbance")
    return "\"" + name + "\" cannot be an axis";
  if (!s.contains(name) || s[name].is_array() || s[name].is_object()) return "not a scenario key";
  s[name] = json_of(value);
  return {};
}

// The case's model: the base model with the Table I overrides written in.
ModelPtr model_with(const mjModel* base, const std::vector<std::pair<std::string, double>>& overrides,
                    std::string* problem) {
  PlantParameters p = read_plant_parameters(base);
  for (const auto& [name, value] : overrides) *parameter_by_name(p, name) = value;
  if (std::string why = check_plant_parameters(p); !why.empty()) {
    *problem = why;
    return nullptr;
  }
  ModelPtr m(mj_copyModel(nullptr, base));
  write_plant_parameters(p, m.get());
  return m;
}

struct Checker {
  const Manifest& manifest;
  Json base;
  ModelPtr base_model;

  // Empty, or why the scenario (with its model overrides) is refused.
  std::string problem(const Json& scenario_json, const std::vector<std::pair<std::string, double>>& overrides,
                      std::string* canonical) const {
    Scenario s;
    try {
      s = parse_scenario(scenario_json.dump(), "the case");
    } catch (const ScenarioError& e) {
      std::string what = e.what();
      return what.substr(what.find(':') + 2);  // "field ...: ...", without the source
    }
    std::string why;
    ModelPtr own;
    const mjModel* m = base_model.get();
    if (!overrides.empty()) {
      own = model_with(base_model.get(), overrides, &why);
      if (!own) return why;
      m = own.get();
    }
    if (why = check_scenario_with_model(s, m); !why.empty()) return why;
    if (canonical) *canonical = scenario_to_json(s);
    return {};
  }
};

// MuJoCo writes an MJCF's numbers with 6 significant digits (mj_saveLastXML, as
// "%g"), so that is what a model axis can hold: its values are rounded to it here, and
// the table shows the value the planner really had.
AxisValue model_value(const AxisValue& v) {
  if (v.is_text) return v;
  char text[32];
  std::snprintf(text, sizeof text, "%g", v.number);
  return {false, std::strtod(text, nullptr), {}};
}

std::string axis_label(const std::string& name, const AxisValue& v) {
  return "axis \"" + name + "\" value " + (v.is_text ? "\"" + v.text + "\"" : to_string(v));
}

}  // namespace

AxisTarget axis_target(const std::string& name) {
  return is_table_parameter(name) ? AxisTarget::kModel : AxisTarget::kScenario;
}

bool is_run_axis(const std::string& name) {
  return name == "run_mode" || name == "duration_s" || name == "replan_every" ||
         name.rfind("disturbance.", 0) == 0 || name.rfind("plant.", 0) == 0;
}

Expansion expand_manifest(const Manifest& manifest) {
  Scenario base_scenario;
  try {
    base_scenario = parse_scenario(manifest.base_json, manifest.base_source);
  } catch (const ScenarioError& e) {
    throw ManifestError(manifest.source + ": base: " + e.what());
  }
  Expansion out;
  if (!base_scenario.model.empty())
    base_scenario.model = std::filesystem::absolute(base_scenario.model).lexically_normal().string();
  out.base_model = base_scenario.model;
  Checker checker{manifest, Json::parse(scenario_to_json(base_scenario)), nullptr};
  try {
    checker.base_model = load_scenario_model(base_scenario);
  } catch (const ModelError& e) {
    throw ManifestError(manifest.source + ": base: " + e.what());
  }

  // The axes in order, each value (grid) or range end (hypercube) checked alone.
  std::vector<std::vector<AxisValue>> hypercube_values(manifest.hypercube.samples);
  const auto points = latin_hypercube_unit(manifest.hypercube.samples,
                                           static_cast<int>(manifest.hypercube.axes.size()), manifest.hypercube.seed);
  for (int k = 0; k < manifest.hypercube.samples; ++k)
    for (std::size_t d = 0; d < manifest.hypercube.axes.size(); ++d) {
      const SampledAxis& a = manifest.hypercube.axes[d];
      const double u = points[k][d];
      const double x = a.log ? a.from * std::pow(a.to / a.from, u) : a.from + (a.to - a.from) * u;
      hypercube_values[k].push_back({false, x, {}});
    }
  std::vector<GridAxis> checked = manifest.grid;
  for (const SampledAxis& a : manifest.hypercube.axes)
    checked.push_back({a.name, {{false, a.from, {}}, {false, a.to, {}}}});
  for (const GridAxis& axis : checked) {
    out.axis_names.push_back(axis.name);
    out.run_jobs = out.run_jobs || is_run_axis(axis.name);
    for (const AxisValue& v : axis.values) {
      Json s = checker.base;
      std::vector<std::pair<std::string, double>> overrides;
      if (axis_target(axis.name) == AxisTarget::kModel) {
        if (v.is_text) throw ManifestError(manifest.source + ": " + axis_label(axis.name, v) + ": expected a number");
        overrides.emplace_back(axis.name, model_value(v).number);
      } else if (std::string why = set_axis(s, axis.name, v); !why.empty()) {
        throw ManifestError(manifest.source + ": axis \"" + axis.name + "\": unknown: " + why +
                            " (a scenario key such as \"dt\", an element such as \"Wu[2]\", "
                            "\"disturbance.torque\", \"plant.alpha\", or a Table I parameter such as \"ki\")");
      }
      if (std::string why = checker.problem(s, overrides, nullptr); !why.empty())
        throw ManifestError(manifest.source + ": " + axis_label(axis.name, v) + ": " + why);
    }
  }

  // The cases: the grid (the last axis fastest), each crossed with every sample.
  std::size_t grid_count = 1;
  for (const GridAxis& a : manifest.grid) grid_count *= a.values.size();
  const std::size_t samples = std::max(1, manifest.hypercube.samples);
  const std::size_t total = grid_count * samples;
  if (total > 1000000) throw ManifestError(manifest.source + ": " + std::to_string(total) + " cases: more than 1000000");
  const int width = std::max<int>(4, static_cast<int>(std::to_string(total - 1).size()));
  for (std::size_t index = 0; index < total; ++index) {
    SweepCase c;
    const std::string digits = std::to_string(index);
    c.name.assign(1 + width - std::min<std::size_t>(width, digits.size()), '0');
    c.name[0] = 'c';
    c.name += digits;
    std::size_t rest = index / samples;
    std::vector<AxisValue> grid_values(manifest.grid.size());
    for (std::size_t a = manifest.grid.size(); a-- > 0;) {
      grid_values[a] = manifest.grid[a].values[rest % manifest.grid[a].values.size()];
      rest /= manifest.grid[a].values.size();
    }
    c.values = grid_values;
    if (manifest.hypercube.samples > 0)
      for (const AxisValue& v : hypercube_values[index % samples]) c.values.push_back(v);
    for (std::size_t a = 0; a < c.values.size(); ++a)
      if (axis_target(out.axis_names[a]) == AxisTarget::kModel) c.values[a] = model_value(c.values[a]);
    Json s = checker.base;
    s["name"] = c.name;
    for (std::size_t a = 0; a < out.axis_names.size(); ++a) {
      if (axis_target(out.axis_names[a]) == AxisTarget::kModel)
        c.model_overrides.emplace_back(out.axis_names[a], c.values[a].number);
      else
        set_axis(s, out.axis_names[a], c.values[a]);
    }
    if (std::string why = checker.problem(s, c.model_overrides, &c.scenario_json); !why.empty()) {
      std::string values;
      for (std::size_t a = 0; a < out.axis_names.size(); ++a)
        values += (a ? ", " : "") + out.axis_names[a] + " = " + to_string(c.values[a]);
      throw ManifestError(manifest.source + ": case " + c.name + " (" + values + "): " + why);
    }
    out.cases.push_back(std::move(c));
  }
  return out;
}

}  // namespace has::sweep
