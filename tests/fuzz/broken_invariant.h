// What a harness does when an input breaks its invariant: say which, and abort, which
// libFuzzer reports as a finding (and keeps the input).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace has::fuzz {

[[noreturn]] inline void broken(const char* harness, const char* invariant, const std::string& detail) {
  std::fprintf(stderr, "%s: broken invariant: %s: %s\n", harness, invariant, detail.c_str());
  std::abort();
}

}  // namespace has::fuzz
