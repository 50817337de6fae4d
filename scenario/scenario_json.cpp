#include "scenario/scenario_json.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstring>
#include <set>
#include <string_view>

#include <nlohmann/json.hpp>

#include "files/atomic_file.h"

namespace has {
namespace {

// Ordered, so that a saved file lists its keys in the documented order.
using Json = nlohmann::ordered_json;

// A bad field value; the caller adds the source and the field name.
struct BadValue : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr std::array kActuatorSets = {ActuatorSet::kHybrid, ActuatorSet::kMotorOnly,
                                      ActuatorSet::kPneumaticOnly};
constexpr std::array kSlackLaws = {SlackLaw::kHard, SlackLaw::kSmooth};
constexpr std::array kBackends = {Backend::kAnalytic, Backend::kMujoco};
constexpr std::array kSchemes = {DiscreteScheme::kExplicitEuler, DiscreteScheme::kMujocoEuler};
constexpr std::array kRunModes = {RunMode::kOpenLoop, RunMode::kFeedback, RunMode::kMpc};
constexpr std::array kReferenceKinds = {ReferenceKind::kConstant, ReferenceKind::kSine,
                                        ReferenceKind::kChirp, ReferenceKind::kCsv};
constexpr std::array kDisturbanceKinds = {Disturbance::Kind::kNone, Disturbance::Kind::kImpulse,
                                          Disturbance::Kind::kStep};

// The file spelling of every enum value, one overload set for read_enum and the
// writers. The model has no names for SlackLaw, so they are defined here.
std::string_view name_of(ActuatorSet v) { return to_string(v); }
std::string_view name_of(SlackLaw v) { return v == SlackLaw::kHard ? "hard" : "smooth"; }
std::string_view name_of(Backend v) { return to_string(v); }
std::string_view name_of(DiscreteScheme v) { return to_string(v); }
std::string_view name_of(RunMode v) { return to_string(v); }
std::string_view name_of(Disturbance::Kind v) { return to_string(v); }
std::string_view name_of(ReferenceKind v) { return to_string(v); }

const std::string& read_string(const Json& v) {
  if (!v.is_string()) throw BadValue(std::string("expected a string, got ") + v.type_name());
  return v.get_ref<const std::string&>();
}

double read_number(const Json& v) {
  if (!v.is_number()) throw BadValue(std::string("expected a number, got ") + v.type_name());
  return v.get<double>();
}

// A whole number that fits an int: nlohmann's get<int>() would wrap 4294967297 to 1.
int read_integer(const Json& v) {
  if (!v.is_number_integer()) {
    const bool fractional = v.is_number_float();
    throw BadValue(std::string("expected a whole number, got ") +
                   (fractional ? "a number with a fraction or exponent" : v.type_name()));
  }
  const bool fits = v.is_number_unsigned()
                        ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX)
                        : v.get<std::int64_t>() >= INT_MIN && v.get<std::int64_t>() <= INT_MAX;
  if (!fits) throw BadValue("the whole number " + v.dump() + " is out of range");
  return static_cast<int>(v.get<std::int64_t>());
}

void expect_object(const Json& v, const char* what) {
  if (!v.is_object()) throw BadValue(std::string("expected an object of ") + what + ", got " + v.type_name());
}

template <int N>
Eigen::Matrix<double, N, 1> read_vector(const Json& v) {
  const std::string expected = "expected an array of " + std::to_string(N) + " numbers, got ";
  if (!v.is_array()) throw BadValue(expected + v.type_name());
  if (v.size() != N) throw BadValue(expected + std::to_string(v.size()));
  Eigen::Matrix<double, N, 1> out;
  for (int k = 0; k < N; ++k) {
    const Json& element = v[static_cast<std::size_t>(k)];
    if (!element.is_number()) {
      throw BadValue(expected + "a " + element.type_name() + " at index " + std::to_string(k));
    }
    out[k] = element.get<double>();
  }
  return out;
}

template <class E, std::size_t N>
E read_enum(const Json& v, const std::array<E, N>& values) {
  std::string allowed;
  for (E e : values) allowed += (allowed.empty() ? "\"" : ", \"") + std::string(name_of(e)) + "\"";
  if (!v.is_string()) throw BadValue("expected one of " + allowed + ", got " + v.type_name());
  const std::string& text = v.get_ref<const std::string&>();
  for (E e : values) {
    if (name_of(e) == text) return e;
  }
  throw BadValue("unknown value \"" + text + "\"; allowed: " + allowed);
}

// nlohmann refuses to write invalid UTF-8; say so here rather than let its type_error out.
Json write_string(const std::string& text) {
  Json out = text;
  try {
    static_cast<void>(out.dump());
  } catch (const Json::type_error&) {
    throw BadValue("is not valid UTF-8, which a JSON file cannot hold");
  }
  return out;
}

Disturbance read_disturbance(const Json& v);
Reference read_reference(const Json& v);
Json write_reference(const Reference& r);

// "plant": {"alpha": 80.0, ...}: names and values are checked by check_run_settings.
std::vector<std::pair<std::string, double>> read_plant(const Json& v) {
  expect_object(v, "plant parameters, e.g. {\"alpha\": 80}");
  std::vector<std::pair<std::string, double>> out;
  for (const auto& item : v.items()) {
    try {
      out.emplace_back(item.key(), read_number(item.value()));
    } catch (const BadValue& e) {
      throw BadValue("parameter \"" + item.key() + "\": " + e.what());
    }
  }
  return out;
}

Json write_plant(const std::vector<std::pair<std::string, double>>& plant) {
  Json out = Json::object();
  for (const auto& [name, value] : plant) out[name] = value;
  return out;
}

template <class E>
Json write_enum(E value) {
  return std::string(name_of(value));
}

template <int N>
Json write_vector(const Eigen::Matrix<double, N, 1>& v) {
  Json out = Json::array();
  for (int k = 0; k < N; ++k) out.push_back(v[k]);
  return out;
}

// One key of the file: how it is read into a Scenario and written from one.
struct Field {
  const char* key;
  void (*read)(const Json& value, Scenario* s);
  Json (*write)(const Scenario& s);
};

// The schema, in file order.
const std::array<Field, 23> kFields = {{
    {"name", [](const Json& v, Scenario* s) { s->name = read_string(v); },
     [](const Scenario& s) { return write_string(s.name); }},
    {"model", [](const Json& v, Scenario* s) { s->model = read_string(v); },
     [](const Scenario& s) { return write_string(s.model); }},
    {"x0", [](const Json& v, Scenario* s) { s->x0 = read_vector<kStateDim>(v); },
     [](const Scenario& s) { return write_vector(s.x0); }},
    {"x_des", [](const Json& v, Scenario* s) { s->x_des = read_vector<kStateDim>(v); },
     [](const Scenario& s) { return write_vector(s.x_des); }},
    {"Wx", [](const Json& v, Scenario* s) { s->Wx = read_vector<kStateDim>(v); },
     [](const Scenario& s) { return write_vector(s.Wx); }},
    {"Wu", [](const Json& v, Scenario* s) { s->Wu = read_vector<kControlDim>(v); },
     [](const Scenario& s) { return write_vector(s.Wu); }},
    {"horizon_s", [](const Json& v, Scenario* s) { s->horizon_s = read_number(v); },
     [](const Scenario& s) { return Json(s.horizon_s); }},
    {"dt", [](const Json& v, Scenario* s) { s->dt = read_number(v); },
     [](const Scenario& s) { return Json(s.dt); }},
    {"actuators", [](const Json& v, Scenario* s) { s->actuators = read_enum(v, kActuatorSets); },
     [](const Scenario& s) { return write_enum(s.actuators); }},
    {"slack", [](const Json& v, Scenario* s) { s->slack = read_enum(v, kSlackLaws); },
     [](const Scenario& s) { return write_enum(s.slack); }},
    {"backend", [](const Json& v, Scenario* s) { s->backend = read_enum(v, kBackends); },
     [](const Scenario& s) { return write_enum(s.backend); }},
    {"scheme", [](const Json& v, Scenario* s) { s->scheme = read_enum(v, kSchemes); },
     [](const Scenario& s) { return write_enum(s.scheme); }},
    {"Wx_run", [](const Json& v, Scenario* s) { s->Wx_run = read_vector<kStateDim>(v); },
     [](const Scenario& s) { return write_vector(s.Wx_run); }},
    {"reference", [](const Json& v, Scenario* s) { s->reference = read_reference(v); },
     [](const Scenario& s) { return write_reference(s.reference); }},
    {"run_mode", [](const Json& v, Scenario* s) { s->run.mode = read_enum(v, kRunModes); },
     [](const Scenario& s) { return write_enum(s.run.mode); }},
    {"duration_s", [](const Json& v, Scenario* s) { s->run.duration_s = read_number(v); },
     [](const Scenario& s) { return Json(s.run.duration_s); }},
    {"replan_every", [](const Json& v, Scenario* s) { s->run.replan_every = read_integer(v); },
     [](const Scenario& s) { return Json(s.run.replan_every); }},
    {"disturbance", [](const Json& v, Scenario* s) { s->run.disturbance = read_disturbance(v); },
     [](const Scenario& s) {
       const Disturbance& d = s.run.disturbance;
       return Json{{"kind", write_enum(d.kind)}, {"time_s", d.time_s}, {"torque", d.torque},
                   {"duration_s", d.duration_s}};
     }},
    {"plant", [](const Json& v, Scenario* s) { s->run.plant = read_plant(v); },
     [](const Scenario& s) { return write_plant(s.run.plant); }},
    {"width", [](const Json& v, Scenario* s) { s->run.width = read_integer(v); },
     [](const Scenario& s) { return Json(s.run.width); }},
    {"height", [](const Json& v, Scenario* s) { s->run.height = read_integer(v); },
     [](const Scenario& s) { return Json(s.run.height); }},
    {"fps", [](const Json& v, Scenario* s) { s->run.fps = read_number(v); },
     [](const Scenario& s) { return Json(s.run.fps); }},
    {"time_s", [](const Json& v, Scenario* s) { s->run.time_s = read_number(v); },
     [](const Scenario& s) { return Json(s.run.time_s); }},
}};

// "disturbance": {"kind": "impulse", "time_s": 0.5, "torque": 5, "duration_s": 0.05};
// absent keys keep their defaults, unknown ones are refused.
Disturbance read_disturbance(const Json& v) {
  expect_object(v, "kind, time_s, torque, duration_s");
  Disturbance d;
  for (const auto& item : v.items()) {
    const std::string& key = item.key();
    if (key == "kind") d.kind = read_enum(item.value(), kDisturbanceKinds);
    else if (key == "time_s") d.time_s = read_number(item.value());
    else if (key == "torque") d.torque = read_number(item.value());
    else if (key == "duration_s") d.duration_s = read_number(item.value());
    else throw BadValue("unknown key \"" + key + "\"; known keys: kind, time_s, torque, duration_s");
  }
  return d;
}


// The keys of each kind besides "kind", required ones first; `required` of them must be there.
struct ReferenceKeys {
  std::vector<const char*> keys;
  std::size_t required;
};
ReferenceKeys reference_keys(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::kConstant: return {{}, 0};
    case ReferenceKind::kSine: return {{"amplitude", "frequency_hz", "offset"}, 2};
    case ReferenceKind::kChirp: return {{"amplitude", "f0_hz", "f1_hz"}, 3};
    case ReferenceKind::kCsv: return {{"path"}, 1};
  }
  return {{}, 0};
}

std::string list_keys(const ReferenceKeys& keys) {
  std::string out = "kind";
  for (const char* k : keys.keys) out += std::string(", ") + k;
  return out;
}

// "reference": {"kind": "sine", "amplitude": 0.3, "frequency_hz": 1, "offset": -0.5}.
// "kind" is required; each kind takes its own keys only (a chirp's f0_hz on a sine is
// refused by name), the required ones must be there; a CSV is read here.
Reference read_reference(const Json& v) {
  expect_object(v, "kind and the kind's parameters, e.g. {\"kind\": \"constant\"}");
  if (!v.contains("kind")) throw BadValue("\"kind\" is missing; one of \"constant\", \"sine\", \"chirp\", \"csv\"");
  Reference r;
  try {
    r.kind = read_enum(v.at("kind"), kReferenceKinds);
  } catch (const BadValue& e) {
    throw BadValue(std::string("\"kind\": ") + e.what());
  }
  const ReferenceKeys keys = reference_keys(r.kind);
  const std::string kind(name_of(r.kind));
  for (const auto& item : v.items()) {
    const std::string& key = item.key();
    if (key == "kind") continue;
    if (std::find(keys.keys.begin(), keys.keys.end(), key) == keys.keys.end()) {
      throw BadValue("key \"" + key + "\" is not one of kind \"" + kind + "\"; its keys: " + list_keys(keys));
    }
    try {
      if (key == "path") r.path = read_string(item.value());
      else {
        const double x = read_number(item.value());
        if (key == "amplitude") r.amplitude = x;
        else if (key == "frequency_hz") r.frequency_hz = x;
        else if (key == "offset") r.offset = x;
        else if (key == "f0_hz") r.f0_hz = x;
        else r.f1_hz = x;
      }
    } catch (const BadValue& e) {
      throw BadValue("\"" + key + "\": " + e.what());
    }
  }
  for (std::size_t k = 0; k < keys.required; ++k) {
    if (!v.contains(keys.keys[k])) {
      throw BadValue("kind \"" + kind + "\" needs \"" + keys.keys[k] + "\" (its keys: " + list_keys(keys) + ")");
    }
  }
  if (r.kind == ReferenceKind::kCsv) {
    constexpr std::size_t kMaxPathBytes = 4096;  // as the "model" path (scenario.cpp)
    if (r.path.size() > kMaxPathBytes) throw BadValue("\"path\" is longer than 4096 bytes");
    try {
      r.samples = std::make_shared<const ReferenceSamples>(read_reference_samples(r.path));
    } catch (const std::runtime_error& e) {
      throw BadValue(std::string("\"path\": ") + e.what());
    }
  }
  return r;
}

Json write_reference(const Reference& r) {
  Json out = Json::object();
  out["kind"] = write_enum(r.kind);
  switch (r.kind) {
    case ReferenceKind::kConstant: break;
    case ReferenceKind::kSine:
      out["amplitude"] = r.amplitude;
      out["frequency_hz"] = r.frequency_hz;
      out["offset"] = r.offset;
      break;
    case ReferenceKind::kChirp:
      out["amplitude"] = r.amplitude;
      out["f0_hz"] = r.f0_hz;
      out["f1_hz"] = r.f1_hz;
      break;
    case ReferenceKind::kCsv: out["path"] = write_string(r.path); break;
  }
  return out;
}

std::string known_keys() {
  std::string keys;
  for (const Field& f : kFields) keys += (keys.empty() ? "" : ", ") + std::string(f.key);
  return keys;
}

std::string field_prefix(const std::string& key) { return "field \"" + key + "\": "; }

// nlohmann's messages start with an id such as "[json.exception.parse_error.101] ".
std::string without_id(const char* what) {
  const std::string_view text(what);
  const auto end = text.find("] ");
  return std::string(text.starts_with('[') && end != text.npos ? text.substr(end + 2) : text);
}

// Parses the text into a top-level object. A parser callback watches the top-level
// keys: nlohmann keeps the last of repeated keys silently, and its number overflow
// error (e.g. 1e999) carries no position, so the key being read is all that places it.
Json parse_object(const std::string& text, const std::string& source) {
  std::string current_key, repeated_key;
  std::set<std::string> seen;
  const auto watch = [&](int depth, Json::parse_event_t event, Json& parsed) {
    if (depth == 1 && event == Json::parse_event_t::key) {
      current_key = parsed.get<std::string>();
      if (!seen.insert(current_key).second && repeated_key.empty()) repeated_key = current_key;
    }
    return true;
  };
  Json doc;
  try {
    doc = Json::parse(text, watch);
  } catch (const Json::out_of_range& e) {  // parse throws it only for number overflow
    const std::string where = current_key.empty() ? "" : field_prefix(current_key);
    throw ScenarioError(source + ": " + where + without_id(e.what()) +
                        " (the number is too large for a double)");
  } catch (const Json::exception& e) {
    throw ScenarioError(source + ": malformed JSON: " + without_id(e.what()));
  }
  if (!doc.is_object()) {
    throw ScenarioError(source + ": expected a JSON object at the top level, got " +
                        doc.type_name());
  }
  if (!repeated_key.empty()) {
    throw ScenarioError(source + ": key \"" + repeated_key + "\" appears more than once");
  }
  return doc;
}

void read_field(const std::string& key, const Json& value, const std::string& source, Scenario* s) {
  const auto field =
      std::find_if(kFields.begin(), kFields.end(), [&](const Field& f) { return key == f.key; });
  if (field == kFields.end()) {
    throw ScenarioError(source + ": unknown key \"" + key + "\"; known keys: " + known_keys());
  }
  try {
    field->read(value, s);
  } catch (const BadValue& e) {
    throw ScenarioError(source + ": " + field_prefix(key) + e.what());
  }
}

// `who` prefixes error messages: the caller, or the file being saved.
std::string to_json_text(const Scenario& s, const std::string& who) {
  Json doc = Json::object();
  for (const Field& f : kFields) {
    // A point-to-point scenario is saved as before tracking existed (the defaults).
    const std::string_view key = f.key;
    if ((key == "Wx_run" || key == "reference") && !is_tracking(s)) continue;
    try {
      doc[f.key] = f.write(s);
    } catch (const BadValue& e) {
      throw ScenarioError(who + ": " + field_prefix(f.key) + e.what());
    }
  }
  return doc.dump(2) + "\n";
}

[[noreturn]] void fail(const std::string& path, const char* what, int error) {
  throw ScenarioError(path + ": " + what + ": " + std::strerror(error));
}

std::string read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot open the scenario file", errno);
  std::string text;
  const auto too_large = [&] {
    ::close(fd);
    throw ScenarioError(path + ": the scenario file is larger than " +
                        std::to_string(kMaxScenarioFileBytes) + " bytes (1 MiB)");
  };
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      fail(path, "cannot read the scenario file", error);
    }
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kMaxScenarioFileBytes) too_large();
  }
  ::close(fd);
  return text;
}

}  // namespace

Scenario parse_scenario(const std::string& json_text, const std::string& source_name) {
  if (json_text.size() > kMaxScenarioFileBytes) {
    throw ScenarioError(source_name + ": the scenario text is larger than " +
                        std::to_string(kMaxScenarioFileBytes) + " bytes (1 MiB)");
  }
  const Json doc = parse_object(json_text, source_name);
  Scenario s;
  for (const auto& item : doc.items()) read_field(item.key(), item.value(), source_name, &s);
  // MuJoCo integrates with its own scheme, so that is the only possible default there.
  if (s.backend == Backend::kMujoco && !doc.contains("scheme")) {
    s.scheme = DiscreteScheme::kMujocoEuler;
  }
  if (const std::string problem = check_scenario(s); !problem.empty()) {
    throw ScenarioError(source_name + ": " + problem);
  }
  return s;
}

Scenario load_scenario(const std::string& path) { return parse_scenario(read_file(path), path); }

std::string scenario_to_json(const Scenario& s) { return to_json_text(s, "scenario_to_json"); }

void save_scenario(const Scenario& s, const std::string& path) {
  if (const std::string problem = check_scenario(s); !problem.empty()) {
    throw ScenarioError(path + ": not saved, the scenario could not be loaded again: " + problem);
  }
  const std::string text = to_json_text(s, path);
  try {
    files::write_file_atomically(path, text);
  } catch (const files::FileError& e) {
    fail(path, "cannot save the scenario file", e.error());
  }
}

}  // namespace has
