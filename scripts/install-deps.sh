#!/usr/bin/env bash
# Installs what vmsim needs from Debian 12 packages, if missing. Idempotent: installs
# nothing (and needs no network) when everything is present. Root, or sudo.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  ninja-build                    # the build tool scripts/build.sh uses (keeps both cores busy)
  libmujoco-dev libqhull-dev     # MuJoCo 2.2.2; its CMake config needs libqhull_r headers
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libpng-dev
  libtinyxml2-dev                # XML parser for vmsim's model checks and newer-MJCF rewrites
  libosmesa6-dev                 # headless OpenGL for offscreen rendering
  libgtest-dev                   # tests
  ffmpeg                         # H.264 encoding (vmsim render) and ffprobe (tests)
  gnuplot-nox                    # plots (vmsim plot, sweep overlay)
  parallel                       # GNU parallel: the sharded-sweep test
  slurm-wlm munge                # a real Slurm for the sharded-sweep test (tests/slurm/)
  python3                        # the input fuzzer (tests/fuzz/fuzz.py, standard library only)
  pybind11-dev python3-dev       # the Python module (python/, built into build/python/)
  python3-pybind11 python3-numpy python3-pytest  # its arrays and its tests (tests/python/)
  clang-format universal-ctags   # the style tests: formatting, no function over 80 lines
  liborocos-kdl-dev              # benchmark only: vmsim bench compares the controller tick with KDL's
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
