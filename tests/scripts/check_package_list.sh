#!/usr/bin/env bash
# Proves scripts/setup.sh's package list complete for the programs the tests and
# scripts run. setup.sh installs with --no-install-recommends, so a program whose
# package is only recommended (xauth, behind xvfb-run) is missing on a fresh Debian 12
# unless its package is named there.
#
# For each program below that the tree calls, the test finds the Debian package that
# owns it (dpkg -S) and requires that package to be named in scripts/setup.sh, or to
# be Essential (present on every Debian). xvfb-run also needs xauth at run time.
# It fails, naming the program and package, when one is missing or not installed.
set -uo pipefail
root=${1:?usage: check_package_list.sh REPO_ROOT}
cd "$root" || exit 2

# Names distinct enough to match only calls (GNU parallel is matched by its --jobs-file
# style flags in the sweep scripts, not by the English word).
# The programs this project runs today; a new one (a cluster scheduler, a screen
# grabber) is added here when the tree starts calling it.
programs=(xvfb-run Xvfb ffmpeg ffprobe xdotool clang-14 clang++-14
          parallel sbatch squeue sinfo slurmctld slurmd munged mungekey munge unmunge)
search_dirs=(tests scripts .ci app render sim engine model scenario plot bench sweep)
failures=0
checked=0

listed_packages=$(sed -n '/^packages=(/,/^)/p' scripts/setup.sh | grep -v '^ *#')

for prog in "${programs[@]}"; do
  grep -rqsw --exclude=check_package_list.sh -- "$prog" "${search_dirs[@]}" || continue
  needed=("$prog")
  [[ "$prog" == xvfb-run ]] && needed+=(xauth)
  for p in "${needed[@]}"; do
    checked=$((checked + 1))
    path=$(command -v "$p") || { echo "FAIL: the tests call $p, which is not installed"; failures=$((failures + 1)); continue; }
    real=$(readlink -f "$path")
    owner() { dpkg -S "$1" 2>/dev/null | grep -v '^diversion' | head -n1 | cut -d: -f1; }
    pkg=$(owner "$real")
    [[ -n "$pkg" ]] || pkg=$(owner "$path")
    if [[ -z "$pkg" ]]; then
      echo "FAIL: $p ($path) belongs to no Debian package: setup.sh cannot install it"
      failures=$((failures + 1)); continue
    fi
    essential=$(dpkg-query -W -f='${Essential}' "$pkg" 2>/dev/null)
    if [[ "$essential" == yes ]]; then
      echo "ok: $p from $pkg (Essential)"
    elif grep -qw -- "$pkg" <<<"$listed_packages"; then
      echo "ok: $p from $pkg (named in scripts/setup.sh)"
    else
      echo "FAIL: the tests or scripts call $p, from Debian package $pkg, which scripts/setup.sh does not install"
      failures=$((failures + 1))
    fi
  done
done

# The check must have something to check: the studio tests run xvfb-run and ffprobe.
if ((checked < 3)); then
  echo "FAIL: only $checked programs found in the tree; the search is broken"
  failures=$((failures + 1))
fi
echo "$((checked - failures)) passed, $failures failed"
((failures == 0))
