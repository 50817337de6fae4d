#include "app/studio/key_chord.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <map>

namespace has::studio {
namespace {

const std::map<std::string, int>& named_keys() {
  static const std::map<std::string, int> keys = {
      {"backspace", GLFW_KEY_BACKSPACE}, {"enter", GLFW_KEY_ENTER},   {"escape", GLFW_KEY_ESCAPE},
      {"esc", GLFW_KEY_ESCAPE},          {"tab", GLFW_KEY_TAB},       {"space", GLFW_KEY_SPACE},
      {"delete", GLFW_KEY_DELETE},       {"home", GLFW_KEY_HOME},     {"end", GLFW_KEY_END},
      {"left", GLFW_KEY_LEFT},           {"right", GLFW_KEY_RIGHT},   {"up", GLFW_KEY_UP},
      {"down", GLFW_KEY_DOWN},           {"f1", GLFW_KEY_F1},         {"f5", GLFW_KEY_F5},
      {"f12", GLFW_KEY_F12},             {"-", GLFW_KEY_MINUS},       {"=", GLFW_KEY_EQUAL},
      {"+", GLFW_KEY_KP_ADD},            {"[", GLFW_KEY_LEFT_BRACKET}, {"]", GLFW_KEY_RIGHT_BRACKET},
      {".", GLFW_KEY_PERIOD},            {",", GLFW_KEY_COMMA},       {"/", GLFW_KEY_SLASH},
      {" ", GLFW_KEY_SPACE}};
  return keys;
}

}  // namespace

std::optional<KeyChord> parse_chord(const std::string& chord) {
  std::string rest = chord;
  std::transform(rest.begin(), rest.end(), rest.begin(), [](unsigned char c) { return std::tolower(c); });
  KeyChord k;
  const struct {
    const char* prefix;
    int mod, key;
  } modifiers[] = {{"ctrl+", GLFW_MOD_CONTROL, GLFW_KEY_LEFT_CONTROL},
                   {"shift+", GLFW_MOD_SHIFT, GLFW_KEY_LEFT_SHIFT},
                   {"alt+", GLFW_MOD_ALT, GLFW_KEY_LEFT_ALT}};
  for (bool found = true; found && rest.size() > 1;) {
    found = false;
    for (const auto& m : modifiers) {
      const std::string p = m.prefix;
      if (rest.compare(0, p.size(), p) == 0 && rest.size() > p.size()) {
        k.mods |= m.mod;
        k.modifiers.push_back(m.key);
        rest.erase(0, p.size());
        found = true;
      }
    }
  }
  if (const auto it = named_keys().find(rest); it != named_keys().end()) {
    k.key = it->second;
  } else if (rest.size() == 1 && std::isalpha(static_cast<unsigned char>(rest[0]))) {
    k.key = GLFW_KEY_A + (rest[0] - 'a');
  } else if (rest.size() == 1 && std::isdigit(static_cast<unsigned char>(rest[0]))) {
    k.key = GLFW_KEY_0 + (rest[0] - '0');
  } else {
    return std::nullopt;
  }
  return k;
}

}  // namespace has::studio
