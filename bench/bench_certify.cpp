// The IPOPT certificate (certify/) on the paper's six runs under both Wu orders: one
// whole certify() call per iteration (wall time: IPOPT is single-threaded, but the
// solves are long enough that the machine's load shows). Counter: the total IPOPT
// iterations over all starts. The costs are in docs/certificate.md.
#include <benchmark/benchmark.h>

#include <string>

#include "app/certify_problem.h"
#include "scenario/scenario.h"

namespace has {
namespace {

const mjModel* ankle() {
  static const ModelPtr model = load_ankle_model(default_model_path());
  return model.get();
}

void BM_Certify(benchmark::State& state, int which, ActuatorSet set, Control wu) {
  Scenario scenario = paper_case(which);
  scenario.actuators = set;
  scenario.Wu = wu;
  const TranscriptionProblem problem = make_transcription_problem(scenario, ankle());
  CertifyResult result;
  for (auto _ : state) {
    result = certify(problem, nullptr);
    benchmark::DoNotOptimize(result.best_cost);
  }
  int iterations = 0;
  for (const CertifyStart& s : result.starts) iterations += s.iterations;
  state.counters["ipopt_iterations"] = iterations;
}

int register_benchmarks() {
  const std::pair<const char*, Control> orders[] = {{"wu_default", kDefaultWu},
                                                    {"wu_printed", kPaperWuAsPrinted}};
  for (const auto& [order, wu] : orders) {
    for (int which : {1, 2}) {
      for (ActuatorSet set : {ActuatorSet::kMotorOnly, ActuatorSet::kPneumaticOnly,
                              ActuatorSet::kHybrid}) {
        const std::string name = std::string("BM_Certify/") + order + "/case" +
                                 std::to_string(which) + "/" + std::string(to_string(set));
        benchmark::RegisterBenchmark(name.c_str(), BM_Certify, which, set, wu)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1)
            ->UseRealTime();
      }
    }
  }
  return 0;
}
const int registered = register_benchmarks();

}  // namespace
}  // namespace has
