#!/usr/bin/env bash
# Sets up, builds and runs every test: the README's second command and what CI runs.
#   1. the whole suite with ctest (build/), which includes the planner-thread tests
#      under ThreadSanitizer (the ctest entry builds them in build-tsan/);
#   2. the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer
#      (build-asan/, every finding fatal, OSMesa's own leaks suppressed);
#   3. the libFuzzer harnesses, FUZZ_SECONDS (default 30) each (scripts/fuzz.sh).
# Each step prints how long it took; docs/testing.md has the measured times.
set -euo pipefail
cd "$(dirname "$0")/.."
step() {  # step NAME COMMAND...: runs it and reports its wall time
  local name=$1 start=$SECONDS
  shift
  echo "=== $name"
  "$@"
  echo "=== $name: $(( (SECONDS - start) / 60 )) min $(( (SECONDS - start) % 60 )) s"
}
release() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHAS_BUILD_TESTS=ON -DHAS_BUILD_BENCHMARKS=ON
  cmake --build build -j2
  ctest --test-dir build --output-on-failure -j2
}
sanitized() {
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHAS_ASAN=ON -DHAS_BUILD_TESTS=ON \
    -DHAS_BUILD_BENCHMARKS=OFF
  cmake --build build-asan -j2
  # The windowed studio under Xvfb (the scripted window session and the xdotool
  # typing test) is left out here: the GLX driver that GLFW loads
  # leaks 112 bytes and is unloaded before LeakSanitizer reports, so its frames are
  # "<unknown module>" and cannot be suppressed by name (docs/testing.md). It runs in
  # the Release suite; the headless studio runs here. The optimality tests (label
  # optimality: minutes of IPOPT, no code of ours that the other tests do not run),
  # the paper's findings and the hybrid's dominance (whole default plans of the
  # three sets, 2 to 6 min each under ASan, on the path the PlanBest tests run here)
  # and the whole reproduction (21 min under ASan, its plans the same path) run in the
  # Release suite only.
  ctest --test-dir build-asan --output-on-failure -j2 -LE optimality \
    -E 'StudioExecutable.AScriptedSessionInAWindowUnderXvfbShowsPanelAndScene|StudioUi.KeysTypedWithXdotoolAtThreeFramesASecondAreAllApplied|^PaperFindings\.|HybridDominates\.|^StudioReproduce\.WritesTheSixRunsTableThreeFiguresAndWeightOrders$'
}
step setup bash scripts/setup.sh
step "suite (Release, with the TSan planner tests)" release
step "suite under ASan + UBSan" sanitized
step fuzzers bash scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
