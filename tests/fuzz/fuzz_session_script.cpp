// The session-script parser on arbitrary bytes: a refusal is a ScriptError naming
// `SOURCE:LINE:`; an accepted script has commands with words, on increasing lines
// that exist in the text.
#include <algorithm>
#include <cstdint>
#include <string>

#include "broken_invariant.h"

#include "app/studio/session_script.h"

namespace {

[[noreturn]] void broken(const char* invariant, const std::string& detail) {
  has::fuzz::broken("fuzz_session_script", invariant, detail);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<has::studio::ScriptCommand> commands;
  try {
    commands = has::studio::parse_script(text, "fuzz");
  } catch (const has::studio::ScriptError& e) {
    if (std::string(e.what()).rfind("fuzz:", 0) != 0) broken("a ScriptError names the source", e.what());
    return 0;
  }
  const long lines = std::count(text.begin(), text.end(), '\n') + 1;
  int previous = 0;
  for (const auto& c : commands) {
    if (c.words.empty() || c.words[0].empty()) broken("a command has a name", std::to_string(c.line));
    if (c.line <= previous || c.line > lines) broken("lines increase within the text", std::to_string(c.line));
    previous = c.line;
  }
  return 0;
}
