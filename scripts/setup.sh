#!/usr/bin/env bash
# Installs exactly the Debian packages mcid's build, tests and plots need. Idempotent: quiet and
# quick when everything is already present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev            # linear algebra (public headers)
  liburdfdom-dev           # URDF parsing (model/)
  libtinyxml-dev           # COLLADA meshes (model/)
  libsuitesparse-dev       # sparse QP storage and products (optimization/)
  coinor-libipopt-dev      # reference and fallback QP solver (optimization/)
  libnlopt-cxx-dev         # offline CoM trajectory optimiser (planning/)
  libglpk-dev              # LPs of the CoM feasible regions (planning/)
  libbullet-dev libbullet-extras-dev  # the plant, float64 build (bullet_sim/)
  libyaml-cpp-dev          # configuration files (app/config)
  nlohmann-json3-dev       # CLI JSON input/output (app/)
  libcli11-dev             # the command-line parser of `mcid` (app/cli)
  libhdf5-dev zlib1g-dev   # run logs: HDF5 with deflate (bullet_sim/log_file)
  python3-h5py             # plots read the HDF5 logs (app/plots)
  libgtest-dev libbenchmark-dev       # tests and benchmarks
  libmujoco-dev libqhull-dev  # MuJoCo, the dynamics oracle (tests only); its CMake config names qhull's headers
  python3-matplotlib       # PNG plots of runs
  parallel                 # runs of `mcid campaign` / `mcid reproduce` (GNU parallel)
  openssh-client openssh-server  # campaigns over ssh (--sshloginfile) and their test
  chromium                 # the replay page's headless-browser test (tests/replay)
  pybind11-dev python3-dev # the Python bindings (python/)
  python3-numpy python3-pytest python3-pandas  # their tests and the example script
  clang-format-14          # the format gate of CI (scripts/format.sh --check)
)
# The replay viewer bundles three.js from npm at configure time (app/replay/viewer). Debian's npm
# is only added when no npm is on PATH (a NodeSource nodejs ships its own and conflicts with it).
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "mcid setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "mcid setup: done"
