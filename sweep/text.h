// The two text helpers the sweep files share: a whole file read into a string, and
// one CSV field (quoted when it holds a comma, a quote or a newline).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace has::sweep {

inline std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

}  // namespace has::sweep
