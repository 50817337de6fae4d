#include "app/studio/numbered_path.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "app/studio/session.h"

namespace has::studio {

std::string next_numbered_path(const std::string& base) {
  namespace fs = std::filesystem;
  const fs::path full = absolute_path(base);
  const fs::path folder = full.parent_path();
  const std::string stem = full.stem().string() + "-", ext = full.extension().string();
  long highest = 0;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= stem.size() + ext.size() || name.compare(0, stem.size(), stem) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    const char* first = name.data() + stem.size();
    const char* last = name.data() + name.size() - ext.size();
    long n = 0;
    const auto [ptr, ec] = std::from_chars(first, last, n);
    if (ec == std::errc() && ptr == last && n > highest) highest = n;
  }
  char number[24];
  std::snprintf(number, sizeof number, "%04ld", highest + 1);
  return (folder / (stem + number + ext)).string();
}

}  // namespace has::studio
