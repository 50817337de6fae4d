#include "app/plan_folder.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "analysis/crossover.h"

namespace has {
namespace {

std::string read_whole(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw PlanFolderError(path + ": missing; a plan folder holds summary.json, trajectory.csv and spectra.csv");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PlanFolderError(path + ": cannot read it: " + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The named columns of a CSV file whose first line is its header; empty cells read as
// absent rows only where `optional` allows it (the final state's controls are empty,
// but no column read here may be).
class CsvColumns {
 public:
  CsvColumns(const std::string& path, const std::vector<std::string>& wanted,
             const std::vector<std::string>& optional = {})
      : path_(path) {
    std::istringstream in(read_whole(path));
    std::string line;
    if (!std::getline(in, line)) throw PlanFolderError(path + ": empty, no header");
    const std::vector<std::string> header = split(line);
    for (const std::string& name : wanted) index_of(header, name, true);
    for (const std::string& name : optional) index_of(header, name, false);
    for (int number = 2; std::getline(in, line); ++number) read_row(split(line), header.size(), number);
  }

  const std::vector<double>& operator[](const std::string& name) const { return values_.at(name); }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::size_t rows() const { return rows_; }

 private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::string::size_type begin = 0;
    for (;;) {
      const auto end = line.find(',', begin);
      cells.push_back(line.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
      if (end == std::string::npos) return cells;
      begin = end + 1;
    }
  }

  void index_of(const std::vector<std::string>& header, const std::string& name, bool required) {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] != name) continue;
      columns_[name] = c;
      values_[name] = {};
      return;
    }
    if (required) throw PlanFolderError(path_ + ": no column \"" + name + "\" in its header");
  }

  void read_row(const std::vector<std::string>& cells, std::size_t width, int number) {
    if (cells.size() != width)
      throw PlanFolderError(path_ + ": line " + std::to_string(number) + ": " + std::to_string(cells.size()) +
                            " cells, the header has " + std::to_string(width));
    for (const auto& [name, c] : columns_) {
      const std::string& cell = cells[c];
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(v))
        throw PlanFolderError(path_ + ": line " + std::to_string(number) + ", column " + name + ": \"" + cell +
                              "\" is not a finite number");
      values_[name].push_back(v);
    }
    ++rows_;
  }

  std::string path_;
  std::map<std::string, std::size_t> columns_;
  std::map<std::string, std::vector<double>> values_;
  std::size_t rows_ = 0;
};

nlohmann::json read_summary(const std::string& path) {
  try {
    return nlohmann::json::parse(read_whole(path));
  } catch (const nlohmann::json::exception& e) {
    throw PlanFolderError(path + ": not JSON: " + e.what());
  }
}

// summary.json's value at `pointer`, or a PlanFolderError naming the key.
template <typename T>
T summary_value(const nlohmann::json& summary, const std::string& path, const std::string& pointer) {
  try {
    return summary.at(nlohmann::json::json_pointer(pointer)).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw PlanFolderError(path + ": no valid \"" + pointer + "\"");
  }
}

analysis::Window window_named(const std::string& name, const std::string& path) {
  if (name == analysis::to_string(analysis::Window::hann)) return analysis::Window::hann;
  if (name == analysis::to_string(analysis::Window::rectangular)) return analysis::Window::rectangular;
  throw PlanFolderError(path + ": \"/spectra/window\": unknown window \"" + name + "\"");
}

}  // namespace

PlanFolder read_plan_folder(const std::string& folder) {
  const std::string summary_path = folder + "/summary.json";
  const std::string trajectory_path = folder + "/trajectory.csv";
  const std::string spectra_path = folder + "/spectra.csv";
  const nlohmann::json summary = read_summary(summary_path);
  const CsvColumns trajectory(trajectory_path, {"theta", "tau_a", "tau_m"}, {"theta_ref"});
  const CsvColumns spectra(spectra_path, {"f", "power_tau_a", "power_tau_m"});

  PlanFolder out;
  out.series.dt = summary_value<double>(summary, summary_path, "/settings/dt");
  out.series.theta = trajectory["theta"];
  out.series.torques.tau_a = trajectory["tau_a"];
  out.series.torques.tau_m = trajectory["tau_m"];
  if (trajectory.has("theta_ref")) {
    out.series.reference = trajectory["theta_ref"];
  } else {  // a point-to-point plan: its target's angle at every knot
    const double target = summary_value<double>(summary, summary_path, "/settings/x_des/0");
    out.series.reference.assign(trajectory.rows(), target);
  }
  // One plan's files: N + 1 samples give floor((N + 1) / 2) + 1 bins.
  const std::size_t bins = trajectory.rows() / 2 + 1;
  if (trajectory.rows() < 2 || spectra.rows() != bins)
    throw PlanFolderError(spectra_path + ": " + std::to_string(spectra.rows()) + " bins, but the " +
                          std::to_string(trajectory.rows()) + " rows of " + trajectory_path + " give " +
                          std::to_string(bins) + ": the files are not of one plan");
  analysis::TorqueSpectra& s = out.spectra.spectra;
  s.window = window_named(summary_value<std::string>(summary, summary_path, "/spectra/window"), summary_path);
  s.frequency = spectra["f"];
  s.power_a = spectra["power_tau_a"];
  s.power_m = spectra["power_tau_m"];
  out.spectra.crossover = analysis::torque_crossover(s);

  const nlohmann::json::json_pointer name_key("/settings/name");
  const std::string name = summary.contains(name_key) ? summary_value<std::string>(summary, summary_path, "/settings/name") : "";
  const std::string kind = summary.contains("tracking")
                               ? summary_value<std::string>(summary, summary_path, "/tracking/reference") + " reference"
                               : std::string("point to point");
  out.title = (name.empty() ? folder : name) + " (" + kind + "): angle, torques and their spectra";
  return out;
}

}  // namespace has
