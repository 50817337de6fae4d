#!/usr/bin/env bash
# Where the studio's idle frame spends its time (docs/user-guide.md, "Where the idle
# frame's time goes"). Builds the studio once more, in a worktree of HEAD with
# docs/bench/frame_breakdown/frame_parts.patch applied: environment switches that
# leave one part of the frame out or put back what the shipped studio replaced (never
# in the shipped studio: a getenv per frame).
# Then runs the idle phase (docs/bench/frame_breakdown/idle.txt) with each switch, twice,
# in a window under Xvfb and headless, and prints fps and the p50 / p99 frame times.
#   bash scripts/frame_breakdown.sh [OUT]   default: out/frame_breakdown
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
out=$(realpath -m "${1:-out/frame_breakdown}")
mkdir -p "$out"
src=$out/src
rev=$(git rev-parse HEAD)
[[ -d $src ]] || git worktree add --detach "$src" "$rev" >/dev/null
git -C "$src" reset -q --hard "$rev"  # its build/ (ignored) is kept for the next run
git -C "$src" apply "$root/docs/bench/frame_breakdown/frame_parts.patch"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$src" -B "$src/build" -DCMAKE_BUILD_TYPE=Release -DHAS_BUILD_TESTS=OFF -DHAS_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
cmake --build "$src/build" -j2 --target hybrid-studio-gui >/dev/null
studio=$src/build/app/hybrid-studio-gui
echo "frame_breakdown: load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| idle frame | window under Xvfb: fps, p50 / p99 ms | headless: fps, p50 / p99 ms |"
echo "|---|---|---|"
# Each variant leaves out a part (NO_*) or puts back what the shipped studio replaced:
# MuJoCo's skybox, MuJoCo's glBitmap text, MuJoCo's default tessellation.
for variant in shipped SKYBOX MUJOCO_TEXT FULL_TESSELLATION NO_GHOSTS NO_TRACE NO_OVERLAY NO_IMGUI NO_VIEW "NO_VIEW NO_IMGUI"; do
  switches=()
  [[ $variant == shipped ]] || for s in $variant; do switches+=("HAS_FRAME_$s=1"); done
  for run in 1 2; do
    cells=()
    for where in window headless; do
      dir=$out/${variant// /+}-$where-$run
      mkdir -p "$dir"
      if [[ $where == window ]]; then
        (cd "$dir" && env "${switches[@]}" xvfb-run -a -s "-screen 0 1280x800x24" "$studio" studio \
           --script "$root/docs/bench/frame_breakdown/idle.txt" >log 2>&1)
      else
        (cd "$dir" && env "${switches[@]}" "$studio" studio --headless \
           --script "$root/docs/bench/frame_breakdown/idle.txt" >log 2>&1)
      fi
      cells+=("$(python3 -c "import json, sys; f = json.load(open(sys.argv[1]))['frames']; \
print(f\"{f['fps']:.1f}, {f['p50_ms']:.1f} / {f['p99_ms']:.1f}\")" "$dir/fps_idle.json")")
    done
    echo "| $variant | ${cells[0]} | ${cells[1]} |"
  done
done
echo "frame_breakdown: load $(cut -d' ' -f1-3 /proc/loadavg)"
