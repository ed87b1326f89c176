#!/usr/bin/env bash
# Installs the Debian packages wsd needs (when run as root and something is missing) and
# configures a Release build with Ninja (and ccache when present) in ${WSD_BUILD_DIR:-build}.
# Idempotent and quiet when everything is there. Sourced by test.sh and reproduce.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libboost-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libceres-dev libnlopt-cxx-dev libompl-dev libgtest-dev libbenchmark-dev
  liburdfdom-dev liborocos-kdl-dev libkdl-parser-dev pybind11-dev python3-pybind11 python3-dev python3-pytest
  python3-matplotlib python3-numpy python3-scipy valgrind parallel ompl-demos chromium
  clang libclang-rt-14-dev clang-format libhdf5-dev python3-h5py python3-pandas python3-mypy python3-yaml)  # python3-pandas: wsd.read_results' DataFrames, python3-mypy: the stub test, python3-yaml: the Python tests read experiment YAML (docs/python.md); libhdf5-dev, python3-h5py: reach maps (docs/formats.md); clang and its libFuzzer runtime: scripts/fuzz.sh; chromium: tests/gate/dashboard_browser.py; clang-format: scripts/format.sh; parallel: scripts/sweep-parallel.sh; ompl-demos (ompl_benchmark_statistics): tests/planner_arena

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "wsd setup: missing Debian packages: ${missing[*]} (run as root, or apt-get install them)" >&2
    exit 2
  fi
  echo "wsd setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >/dev/null
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_dir=${WSD_BUILD_DIR:-build}
# ccache keys on paths relative to the source folder, so a fresh clone elsewhere reuses the cache.
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
# CI (CI=true) treats compiler warnings as errors.
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWSD_WERROR=$werror >/dev/null
else
  cmake "$build_dir" >/dev/null
fi
cmake --build "$build_dir" -- -j"$(nproc)"
