#include "scenario/reference.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <cstring>
#include <stdexcept>

namespace has {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMaxOmega = 100.0;  // rad/s, the range of x0 and x_des (scenario.cpp)
constexpr std::uintmax_t kMaxCsvBytes = 16u << 20;

std::string field() { return "field \"reference\": "; }

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    cell.erase(0, cell.find_first_not_of(" \t\r"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    cells.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// The whole cell as a finite double, or an error naming the line and column.
double parse_cell(const std::string& cell, const std::string& where, const std::string& column) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != cell.size() || !std::isfinite(value)) {
    throw std::runtime_error(where + ": column " + column + " is \"" + cell + "\", not a finite number");
  }
  return value;
}

// d theta / dt at the samples: central differences inside, one-sided at the ends.
std::vector<double> differentiate(const std::vector<double>& t, const std::vector<double>& theta) {
  const std::size_t n = t.size();
  std::vector<double> omega(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1;
    const std::size_t b = k + 1 == n ? n - 1 : k + 1;
    omega[k] = (theta[b] - theta[a]) / (t[b] - t[a]);
  }
  return omega;
}

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  if (at <= t.front()) return y.front();
  if (at >= t.back()) return y.back();
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin());
  const std::size_t lo = hi - 1;
  const double s = (at - t[lo]) / (t[hi] - t[lo]);
  return (1.0 - s) * y[lo] + s * y[hi];
}

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string check_range(const char* key, double v, double lo, double hi) {
  if (!std::isfinite(v)) return field() + "\"" + key + "\" is not finite";
  if (v < lo || v > hi) {
    return field() + "\"" + key + "\" is " + number(v) + ", outside [" + number(lo) + ", " + number(hi) + "]";
  }
  return {};
}

}  // namespace

std::string_view to_string(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::kConstant: return "constant";
    case ReferenceKind::kSine: return "sine";
    case ReferenceKind::kChirp: return "chirp";
    case ReferenceKind::kCsv: return "csv";
  }
  return "unknown";
}

ReferenceSamples read_reference_samples(const std::string& path) {
  // Only a regular file of bounded size: a FIFO or /dev/zero would never end.
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw std::runtime_error(path + ": cannot open the reference CSV (not a regular file)");
  }
  if (std::filesystem::file_size(path, error) > kMaxCsvBytes) {
    throw std::runtime_error(path + ": the reference CSV is larger than 16 MiB");
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the reference CSV");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": the reference CSV is empty");
  const std::vector<std::string> header = split_commas(line);
  const bool two = header == std::vector<std::string>{"t", "theta"};
  const bool three = header == std::vector<std::string>{"t", "theta", "omega"};
  if (!two && !three) {
    throw std::runtime_error(path + ": line 1: the header is \"" + line +
                             "\"; expected \"t,theta\" or \"t,theta,omega\"");
  }
  ReferenceSamples samples;
  samples.omega_given = three;
  const std::size_t columns = header.size();
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ": line " + std::to_string(number);
    const std::vector<std::string> cells = split_commas(line);
    if (cells.size() != columns) {
      throw std::runtime_error(where + ": " + std::to_string(cells.size()) + " columns, the header has " +
                               std::to_string(columns));
    }
    const double t = parse_cell(cells[0], where, "t");
    if (!samples.t.empty() && !(t > samples.t.back())) {
      throw std::runtime_error(where + ": t = " + cells[0] + " does not increase");
    }
    samples.t.push_back(t);
    samples.theta.push_back(parse_cell(cells[1], where, "theta"));
    if (three) samples.omega.push_back(parse_cell(cells[2], where, "omega"));
  }
  if (samples.t.size() < 2) throw std::runtime_error(path + ": the reference CSV needs at least two rows");
  if (!three) samples.omega = differentiate(samples.t, samples.theta);
  return samples;
}

ReferencePoint reference_at(const Reference& r, double t, double horizon_s, const State& x_des) {
  switch (r.kind) {
    case ReferenceKind::kConstant: return {x_des[kTheta], x_des[kOmega]};
    case ReferenceKind::kSine: {
      const double w = 2.0 * kPi * r.frequency_hz;
      return {r.offset + r.amplitude * std::sin(w * t), r.amplitude * w * std::cos(w * t)};
    }
    case ReferenceKind::kChirp: {
      const double sweep = (r.f1_hz - r.f0_hz) / horizon_s;  // Hz per second
      const double phase = 2.0 * kPi * (r.f0_hz * t + 0.5 * sweep * t * t);
      const double rate = 2.0 * kPi * (r.f0_hz + sweep * t);
      return {r.amplitude * std::sin(phase), r.amplitude * rate * std::cos(phase)};
    }
    case ReferenceKind::kCsv: {
      const ReferenceSamples& s = *r.samples;
      return {interpolate(s.t, s.theta, t), interpolate(s.t, s.omega, t)};
    }
  }
  return {};
}

std::vector<State> reference_states(const Reference& r, const State& x_des, double dt, int steps) {
  if (r.kind == ReferenceKind::kConstant) return {};
  std::vector<State> states(static_cast<std::size_t>(steps) + 1, x_des);
  const double horizon_s = steps * dt;
  for (int k = 0; k <= steps; ++k) {
    const ReferencePoint p = reference_at(r, k * dt, horizon_s, x_des);
    states[k][kTheta] = p.theta;
    states[k][kOmega] = p.omega;
  }
  return states;
}

std::string check_reference(const Reference& r, double horizon_s, double dt) {
  const double nyquist = 0.5 / dt;
  switch (r.kind) {
    case ReferenceKind::kConstant: return {};
    case ReferenceKind::kSine: {
      for (const std::string& p : {check_range("amplitude", r.amplitude, 0.0, kPi),
                                   check_range("offset", r.offset, -kPi, kPi),
                                   check_range("frequency_hz", r.frequency_hz, 0.0, nyquist)}) {
        if (!p.empty()) return p + (p.find("frequency") != std::string::npos ? " (below half the sampling rate 1 / dt)" : "");
      }
      if (std::abs(r.offset) + r.amplitude > kPi) {
        return field() + "|offset| + amplitude is " + number(std::abs(r.offset) + r.amplitude) +
               ": the angle would leave [-pi, pi]";
      }
      if (r.amplitude * 2.0 * kPi * r.frequency_hz > kMaxOmega) {
        return field() + "amplitude * 2 pi frequency_hz is " + number(r.amplitude * 2.0 * kPi * r.frequency_hz) +
               " rad/s, beyond the 100 rad/s of the state's range";
      }
      return {};
    }
    case ReferenceKind::kChirp: {
      for (const std::string& p : {check_range("amplitude", r.amplitude, 0.0, kPi),
                                   check_range("f0_hz", r.f0_hz, 0.0, nyquist),
                                   check_range("f1_hz", r.f1_hz, 0.0, nyquist)}) {
        if (!p.empty()) return p + (p.find("_hz") != std::string::npos ? " (below half the sampling rate 1 / dt)" : "");
      }
      const double peak = r.amplitude * 2.0 * kPi * std::max(r.f0_hz, r.f1_hz);
      if (peak > kMaxOmega) {
        return field() + "amplitude * 2 pi max(f0_hz, f1_hz) is " + number(peak) +
               " rad/s, beyond the 100 rad/s of the state's range";
      }
      return {};
    }
    case ReferenceKind::kCsv: {
      if (!r.samples) return field() + "\"path\": the CSV \"" + r.path + "\" was not read";
      const ReferenceSamples& s = *r.samples;
      if (s.t.front() > 0.0 || s.t.back() < horizon_s) {
        return field() + "\"path\": the CSV covers t in [" + number(s.t.front()) + ", " + number(s.t.back()) +
               "] s, not the whole horizon [0, " + number(horizon_s) + "] s";
      }
      for (std::size_t k = 0; k < s.t.size(); ++k) {
        if (std::abs(s.theta[k]) > kPi) {
          return field() + "\"path\": theta at t = " + number(s.t[k]) + " is " + number(s.theta[k]) +
                 ", outside [-pi, pi]";
        }
        if (std::abs(s.omega[k]) > kMaxOmega) {
          return field() + "\"path\": omega at t = " + number(s.t[k]) + " is " + number(s.omega[k]) +
                 ", outside [-100, 100] rad/s";
        }
      }
      return {};
    }
  }
  return {};
}

bool same_reference(const Reference& a, const Reference& b) {
  const auto bits = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return a.kind == b.kind && bits(a.amplitude, b.amplitude) && bits(a.frequency_hz, b.frequency_hz) &&
         bits(a.offset, b.offset) && bits(a.f0_hz, b.f0_hz) && bits(a.f1_hz, b.f1_hz) && a.path == b.path;
}

}  // namespace has
