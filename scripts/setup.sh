#!/usr/bin/env bash
# Installs the Debian 12 packages tgrsim needs: `main` what the main job needs to build and run
# the programs, `all` (the default) also what the tests, benchmarks, fuzzing and tooling need.
#   scripts/setup.sh [main|all]
# Idempotent: runs `apt-get update` and `apt-get install` only when a package is missing.
set -euo pipefail

# What the main job (scripts/run-main.sh) needs: the compilers and the libraries tgrsim links.
main_packages=(
  cmake
  g++
  ninja-build
  pkg-config
  libcli11-dev
  nlohmann-json3-dev
  libeigen3-dev
  libyaml-cpp-dev
  libopencv-dev
  libmujoco-dev
  libqhull-dev           # makes find_package(mujoco) generate (its target names the qhull headers)
  libosmesa6-dev
  libavcodec-dev         # the report's H.264 overlay video (harness/h264_writer.h), with libavformat, libavutil
  libavformat-dev
  libavutil-dev
  ccache                 # compiler cache (cmake/TgrsimOptions.cmake), kept in the home folder across builds
)
# What the tests, benchmarks, fuzzing, the Python module and the offline tooling add.
test_packages=(
  libgtest-dev
  libgmock-dev
  libbenchmark-dev
  libopencv-contrib-dev  # cv::omnidir, the reference for the double-sphere camera test
  python3-dev            # the Python module (python/): its headers and interpreter
  pybind11-dev
  python3-pytest         # the Python module's tests (tests/python)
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
)

packages=("${main_packages[@]}")
case "${1:-all}" in
  main) ;;
  all) packages+=("${test_packages[@]}") ;;
  *)
    echo "setup: unknown set '$1' (main or all)" >&2
    exit 2
    ;;
esac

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
