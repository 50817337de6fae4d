// MJCF loading on arbitrary bytes, through load_ankle_model from a file (as a user's
// model arrives): a refusal is a ModelError; an accepted model passes
// check_ankle_model, its parameters pass check_plant_parameters, and MuJoCo warned
// nothing while compiling it.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "broken_invariant.h"

#include "model/ankle_model.h"
#include "model/mujoco_messages.h"

namespace {

[[noreturn]] void broken(const char* invariant, const std::string& detail) {
  has::fuzz::broken("fuzz_mjcf", invariant, detail);
}

// One file per fuzzing process (libFuzzer's -jobs/-workers run several).
const std::string& input_path() {
  static const std::string path = "/tmp/has_fuzz_mjcf_" + std::to_string(::getpid()) + ".xml";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(input_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  has::ModelPtr m;
  try {
    m = has::load_ankle_model(input_path());
  } catch (const has::ModelError&) {
    return 0;
  }
  if (const std::string problem = has::check_ankle_model(m.get()); !problem.empty())
    broken("an accepted model passes check_ankle_model", problem);
  if (const std::string problem = has::check_plant_parameters(has::read_plant_parameters(m.get()));
      !problem.empty())
    broken("an accepted model's parameters pass check_plant_parameters", problem);
  if (!has::take_mujoco_warnings().empty()) broken("an accepted model compiled without warnings", "");
  return 0;
}
