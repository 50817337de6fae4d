// The scenario parser on arbitrary bytes: a refusal is a ScenarioError, and whatever
// it accepts survives a round trip (scenario_to_json, parse again) bit for bit and is
// one check_scenario accepts.
#include <cstdint>
#include <string>

#include "broken_invariant.h"

#include "scenario/scenario_json.h"

namespace {

[[noreturn]] void broken(const char* invariant, const std::string& detail) {
  has::fuzz::broken("fuzz_scenario", invariant, detail);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  has::Scenario first;
  try {
    first = has::parse_scenario(text, "fuzz");
  } catch (const has::ScenarioError&) {
    return 0;  // refused, with a message: fine
  }
  if (const std::string problem = has::check_scenario(first); !problem.empty())
    broken("an accepted scenario passes check_scenario", problem);
  std::string saved;
  try {
    saved = has::scenario_to_json(first);
  } catch (const has::ScenarioError& e) {
    broken("an accepted scenario can be written", e.what());
  }
  try {
    if (!has::same_scenario(has::parse_scenario(saved, "saved"), first))
      broken("parse(save(parse(x))) == parse(x)", saved);
  } catch (const has::ScenarioError& e) {
    broken("a saved scenario reads back", e.what());
  }
  return 0;
}
