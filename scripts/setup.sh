#!/usr/bin/env bash
# Installs the Debian 12 packages tgrsim needs to build, test and run.
# Idempotent: runs `apt-get update` and `apt-get install` only when a package is missing.
set -euo pipefail

packages=(
  cmake
  g++
  ninja-build
  pkg-config
  libgtest-dev
  libgmock-dev
  libbenchmark-dev
  libcli11-dev
  nlohmann-json3-dev
  libeigen3-dev
  libyaml-cpp-dev
  libopencv-dev
  libopencv-contrib-dev  # cv::omnidir, the reference for the double-sphere camera test
  libmujoco-dev
  libqhull-dev           # makes find_package(mujoco) generate (its target names the qhull headers)
  libosmesa6-dev
  python3-torch          # reid/train.py (offline tooling; its smoke test runs in the suite)
  python3-onnx
  python3-numpy
  python3-pil
  slurmctld              # scripts/slurm and the one-node cluster test (label slurm)
  slurmd
  slurm-client
  munge
  clang                  # the fuzz preset (scripts/fuzz.sh): clang with libFuzzer
  libclang-rt-14-dev     # libFuzzer and the sanitizer runtimes for clang
  ccache                 # compiler cache (cmake/TgrsimOptions.cmake), kept in the home folder across builds
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "${package}" 2>/dev/null || true)
  if [[ "${status}" != "install ok installed" ]]; then
    missing+=("${package}")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "setup: missing packages (${missing[*]}) and not root; run this script as root" >&2
    exit 1
  fi
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
