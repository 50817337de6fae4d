#!/usr/bin/env bash
# Sets up, builds and runs the main job: the README's first command. Until the
# interactive studio exists, the main job is the headless reproduction of the paper.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHAS_BUILD_TESTS=OFF -DHAS_BUILD_BENCHMARKS=OFF
cmake --build build -j2 --target hybrid-studio
./build/app/hybrid-studio reproduce --out out/reproduce
