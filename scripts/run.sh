#!/usr/bin/env bash
# Sets up, builds and runs the main job: the README's first command. With a display it
# opens the interactive studio; without one it says so and runs the headless
# reproduction of the paper instead (out/reproduce), the other headless commands
# being listed in the README.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHAS_BUILD_TESTS=OFF -DHAS_BUILD_BENCHMARKS=OFF
cmake --build build -j2 --target hybrid-studio
if [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; then
  exec ./build/app/hybrid-studio studio "$@"
fi
echo "run.sh: no display (neither DISPLAY nor WAYLAND_DISPLAY is set): not opening the studio."
echo "run.sh: headless instead: reproducing the paper into out/reproduce; see README.md for"
echo "run.sh: record, screenshot and 'studio --headless --script FILE'."
./build/app/hybrid-studio reproduce --out out/reproduce
