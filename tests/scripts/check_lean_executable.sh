#!/usr/bin/env bash
# Proves the planning executable lean: hybrid-studio (plan, certify, sweep) must load
# no GL, windowing or plotting library, directly or through another library: ldd lists
# every shared object the loader maps at start. The drawing commands live in
# hybrid-studio-gui, which must exist beside it and must be the one loading them (the
# control: the same check finds them there, so it cannot pass by reading the wrong list).
set -uo pipefail
exe=${1:?usage: check_lean_executable.sh HYBRID_STUDIO}
gui=$(dirname "$exe")/hybrid-studio-gui
forbidden='^(libOSMesa|libGL|libEGL|libglfw|libmgl|libimgui|libX11|libLLVM|libhdf5|libcurl)'
failures=0

all=$(ldd "$exe" | awk '{print $1}')
[[ $(wc -l <<<"$all") -gt 3 ]] || { echo "FAIL: ldd listed almost nothing for $exe: $all"; exit 1; }
if grep -Eq "$forbidden" <<<"$all"; then
  echo "FAIL: $exe loads: $(grep -E "$forbidden" <<<"$all" | tr '\n' ' ')"
  failures=$((failures + 1))
fi
echo "hybrid-studio loads $(wc -l <<<"$all") shared objects: $(tr '\n' ' ' <<<"$all")"

[[ -x "$gui" ]] || { echo "FAIL: $gui is missing: the drawing commands would have nowhere to go"; exit 1; }
gui_all=$(ldd "$gui" | awk '{print $1}')
for lib in libmgl libglfw libOSMesa; do
  grep -q "^$lib" <<<"$gui_all" || { echo "FAIL: $gui does not load $lib: the check reads the wrong thing"; failures=$((failures + 1)); }
done
((failures == 0)) && echo "ok: hybrid-studio loads no GL or plotting library; hybrid-studio-gui does"
((failures == 0))
