// Shared by the studio tests: short scenarios (planned in well under a second), waiting
// for a session's planners without a render loop, and running the hybrid-studio
// executable, under xvfb-run for the window or with --headless.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "../app/test_support.h"
#include "app/studio/session.h"
#include "scenario/scenario.h"

namespace has::test {

// Case 1 over a 0.5 s horizon, a trial of 0.8 s: the plan of the paper, shortened.
inline Scenario short_case(int which = 1) {
  Scenario s = paper_case(which);
  s.horizon_s = 0.5;
  s.run.duration_s = 0.8;
  return s;
}

// Polls until the newest plan request is answered (and the comparison, if asked).
// The cap only keeps a broken build from hanging the suite; nothing is timed.
inline bool settle(studio::StudioSession& s, bool comparison = false) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  for (;;) {
    s.poll();
    const bool done = !s.plan_pending() && (!comparison || s.comparison().complete());
    if (done) return true;
    if (std::chrono::steady_clock::now() > give_up) return false;
    s.wait_for_planners(std::chrono::milliseconds(20));
  }
}

// hybrid-studio with (already quoted) arguments, optionally inside xvfb-run with a
// 1280x800 screen; stdout and stderr go to files in `tmp`.
inline Exited run_studio(const std::string& arguments, const TempFolder& tmp, bool xvfb,
                         const std::string& env = "") {
  return studio(arguments, tmp, env + (xvfb ? "xvfb-run -a -s '-screen 0 1280x800x24' " : ""));
}

}  // namespace has::test
