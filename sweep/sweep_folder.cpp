#include "sweep/sweep_folder.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "sweep/text.h"

#include "files/atomic_file.h"
#include "model/ankle_model.h"

namespace has::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string quoted(const std::string& text) {  // one /bin/sh word
  std::string out = "'";
  for (char ch : text) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

void write(const fs::path& path, const std::string& content) {
  try {
    files::write_file_atomically(path.string(), content);
  } catch (const files::FileError& e) {
    throw ManifestError(std::string("cannot write the sweep folder: ") + e.what());
  }
}

void make_folder(const fs::path& folder) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error || !fs::is_directory(folder))
    throw ManifestError("cannot create " + folder.string() + ": " + (error ? error.message() : "not a folder"));
}

// The MJCF of a case with Table I overrides: the base model with the values written in,
// saved by MuJoCo from the last XML it loaded, then loaded back and compared, so a
// value the file cannot hold is an error here, not a wrong plan later.
void write_case_model(const SweepCase& c, const std::string& base_model, const fs::path& path) {
  ModelPtr base = load_ankle_model(base_model.empty() ? default_model_path() : base_model);
  PlantParameters p = read_plant_parameters(base.get());
  for (const auto& [name, value] : c.model_overrides) *parameter_by_name(p, name) = value;
  write_plant_parameters(p, base.get());
  const std::string staged = path.string() + ".staged";
  char error[1000] = "";
  if (!mj_saveLastXML(staged.c_str(), base.get(), error, sizeof error))
    throw ManifestError("cannot write " + path.string() + ": " + error);
  fs::rename(staged, path);
  const PlantParameters back = read_plant_parameters(load_ankle_model(path.string()).get());
  PlantParameters copy = back;
  for (const auto& [name, value] : c.model_overrides) {
    const double written = *parameter_by_name(copy, name);
    // The values were rounded to the 6 digits MuJoCo writes (expand.h): they read back
    // exactly, or a parameter was lost on the way.
    if (written != value)
      throw ManifestError(path.string() + ": " + name + " reads back as " + std::to_string(written) +
                          ", not " + std::to_string(value));
  }
}

}  // namespace

std::vector<Job> make_jobs(const Expansion& expansion, const PlanOptions& plan) {
  std::vector<Job> jobs;
  for (const SweepCase& c : expansion.cases) {
    Job j;
    j.name = c.name;
    j.log = "logs/" + c.name + ".log";
    if (expansion.run_jobs) {
      j.args = {"record", "cases/" + c.name + ".json", "--out", "results/" + c.name + "/run.mp4"};
      j.done_file = "results/" + c.name + "/run.csv";
    } else {
      // No figure per job: a sweep starts thousands of plans, each would start the
      // drawing executable; `hybrid-studio figure results/NAME` draws the ones wanted.
      j.args = {"plan", "cases/" + c.name + ".json", "--out", "results/" + c.name, "--no-figure"};
      if (plan.single_start) j.args.push_back("--single-start");
      char budget[32];
      std::snprintf(budget, sizeof budget, "%.17g", plan.budget_s);
      j.args.insert(j.args.end(), {"--budget", budget});
      j.done_file = "results/" + c.name + "/summary.json";
    }
    jobs.push_back(std::move(j));
  }
  return jobs;
}

std::string job_shell_line(const Job& job, const std::string& dir, const std::string& executable) {
  std::string command = quoted(executable);
  for (const std::string& a : job.args) command.append(" ").append(quoted(a));
  const std::string result = fs::path(job.done_file).parent_path().string();
  return "cd " + quoted(dir) + " && { test -f " + quoted(job.done_file) + " || { mkdir -p " + quoted(result) +
         " && " + command + " > " + quoted(job.log) + " 2>&1; }; }";
}

bool job_complete(const Job& job, const std::string& dir) { return fs::exists(fs::path(dir) / job.done_file); }

void write_sweep_folder(const std::string& dir, const Manifest& manifest, const Expansion& expansion,
                        const std::vector<Job>& jobs, const std::string& executable) {
  const fs::path root = fs::absolute(dir).lexically_normal();
  std::string table = "case";
  for (const std::string& a : expansion.axis_names) table.append(",").append(csv_field(a));
  table += "\n";
  std::uint64_t cases_hash = 14695981039346656037ull;  // FNV-1a over every case file
  for (const SweepCase& c : expansion.cases) {
    table += c.name;
    for (const AxisValue& v : c.values) table.append(",").append(csv_field(to_string(v)));
    table += "\n";
    for (char ch : c.scenario_json) cases_hash = (cases_hash ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  }
  std::string lines;
  for (const Job& j : jobs) lines += job_shell_line(j, root.string(), executable) + "\n";
  Json record;
  record["manifest"] = manifest.source;
  record["base"] = manifest.base_source;
  record["axes"] = expansion.axis_names;
  record["cases"] = expansion.cases.size();
  record["jobs"] = expansion.run_jobs ? "record" : "plan";
  record["cases_fnv1a"] = std::to_string(cases_hash);
  const std::string text = record.dump(2) + "\n";
  // The same sweep again resumes; another one never mixes its results with these.
  if (fs::exists(root / "sweep.json")) {
    const Json old = Json::parse(read_whole_file(root / "sweep.json"), nullptr, false);
    if (old.is_discarded() || old.value("cases_fnv1a", "") != record["cases_fnv1a"] ||
        read_whole_file(root / "cases.csv") != table || read_whole_file(root / "jobs.txt") != lines)
      throw ManifestError(root.string() + " holds a different sweep (other cases or jobs): use another --out folder");
  } else if (fs::exists(root) && !fs::is_empty(root)) {
    throw ManifestError(root.string() + " is not empty and holds no sweep: use an empty or new --out folder");
  }
  for (const char* sub : {"cases", "results", "logs"}) make_folder(root / sub);

  for (const SweepCase& c : expansion.cases) {
    Json s = Json::parse(c.scenario_json);
    if (!c.model_overrides.empty()) {
      write_case_model(c, expansion.base_model, root / "cases" / (c.name + ".xml"));
      s["model"] = "cases/" + c.name + ".xml";  // relative to DIR, where every job runs
    }
    write(root / "cases" / (c.name + ".json"), s.dump(2) + "\n");
  }
  write(root / "cases.csv", table);
  write(root / "jobs.txt", lines);
  write(root / "sweep.json", text);
}

std::string write_slurm_script(const std::string& dir, std::size_t job_count, std::size_t chunk) {
  const fs::path root = fs::absolute(dir).lexically_normal();
  const std::size_t tasks = (job_count + chunk - 1) / chunk;
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# A Slurm job array over " << root.string() << "/jobs.txt: task k runs lines\n"
    << "# k*" << chunk << "+1 .. (k+1)*" << chunk << ", each an ordinary hybrid-studio job that is skipped\n"
    << "# when its result is complete (so resubmitting resumes). Submit: sbatch " << (root / "sweep.sbatch").string()
    << "\n"
    << "#SBATCH --job-name=has-sweep\n"
    << "#SBATCH --array=0-" << (tasks == 0 ? 0 : tasks - 1) << "\n"
    << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (root / "logs" / "slurm-%A_%a.out").string() << "\n"
    << "first=$((SLURM_ARRAY_TASK_ID * " << chunk << " + 1))\n"
    << "last=$((first + " << chunk - 1 << "))\n"
    << "sed -n \"${first},${last}p\" " << quoted((root / "jobs.txt").string()) << " | while IFS= read -r line; do\n"
    << "  /bin/sh -c \"$line\" || echo \"job failed: $line\" >&2\n"
    << "done\n";
  const fs::path path = root / "sweep.sbatch";
  write(path, s.str());
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  return path.string();
}

CaseTable read_case_table(const std::string& dir) {
  const fs::path root(dir);
  const std::string sweep_text = read_whole_file(root / "sweep.json");
  const Json sweep = Json::parse(sweep_text, nullptr, false);
  if (sweep.is_discarded() || !sweep.contains("axes"))
    throw ManifestError(dir + ": no sweep here (sweep.json missing or unreadable)");
  CaseTable t;
  t.axis_names = sweep["axes"].get<std::vector<std::string>>();
  t.run_jobs = sweep.value("jobs", "plan") == "record";
  std::istringstream in(read_whole_file(root / "cases.csv"));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::string field;
    bool quoted_field = false;
    for (std::size_t k = 0; k < line.size(); ++k) {
      const char ch = line[k];
      if (quoted_field) {
        if (ch == '"' && k + 1 < line.size() && line[k + 1] == '"') field += '"', ++k;
        else if (ch == '"') quoted_field = false;
        else field += ch;
      } else if (ch == '"') {
        quoted_field = true;
      } else if (ch == ',') {
        row.push_back(field), field.clear();
      } else {
        field += ch;
      }
    }
    row.push_back(field);
    if (row.size() != t.axis_names.size() + 1) throw ManifestError(dir + "/cases.csv: a row with the wrong number of fields");
    t.rows.push_back(std::move(row));
  }
  if (t.rows.size() != sweep.value("cases", std::size_t{0}))
    throw ManifestError(dir + "/cases.csv: " + std::to_string(t.rows.size()) + " cases, sweep.json says " +
                        std::to_string(sweep.value("cases", 0)));
  return t;
}

}  // namespace has::sweep
