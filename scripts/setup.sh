#!/usr/bin/env bash
# Installs the Debian 12 packages the studio builds and runs with, if any is missing.
# Idempotent: when everything is there it only runs dpkg-query and exits.
set -euo pipefail

# Installed with --no-install-recommends, so every package a program comes from is
# named here, recommended ones too: xvfb-run needs xauth, which xvfb only recommends.
# tests/scripts/check_package_list.sh fails when a program the tests or scripts call
# comes from a package missing here. clang-14 and its runtime libraries build the
# libFuzzer harnesses (scripts/fuzz.sh); the ASan and TSan builds use GCC's own.
packages=(
  build-essential cmake pkg-config
  libmujoco-dev libeigen3-dev nlohmann-json3-dev libcli11-dev
  coinor-libipopt-dev
  libmgl-dev libpng-dev
  libglfw3-dev libimgui-dev libstb-dev libosmesa6-dev
  ffmpeg xvfb xauth xdotool
  libgtest-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev
  parallel slurm-wlm slurmctld slurmd slurm-client munge
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
  echo "setup: missing packages: ${missing[*]}" >&2
  echo "setup: run as root (or: sudo apt-get install ${missing[*]})" >&2
  exit 1
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
