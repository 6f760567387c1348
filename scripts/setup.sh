#!/usr/bin/env bash
# Shared setup of demo.sh and test.sh: installs the Debian packages discern needs (only when one
# is missing, and only then runs apt-get update), then configures a Release build. The Python
# packages build the Python module (pybind11-dev, python3-dev, python3-numpy) and run its tests
# and examples (python3-scipy, python3-pytest, python3-matplotlib; docs/python.md).
#
#   DISCERN_BUILD_DIR  build directory (default: build, in the source tree)
#   DISCERN_JOBS       parallel build jobs (default: 2)
# Sourced by the other scripts; defines discern_setup, discern_find_clang and the variables ROOT,
# BUILD_DIR, JOBS.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${DISCERN_BUILD_DIR:-$ROOT/build}"
JOBS="${DISCERN_JOBS:-2}"

DISCERN_PACKAGES=(cmake make g++ libeigen3-dev libsuitesparse-dev catch2 zlib1g-dev
                  libcli11-dev nlohmann-json3-dev libfmt-dev liblip-dev gnuplot-nox
                  pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest
                  python3-matplotlib)

discern_install_packages() {
  if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
    echo "setup: no apt-get/dpkg here; assuming these are installed: ${DISCERN_PACKAGES[*]}" >&2
    return 0
  fi
  local missing=() pkg
  for pkg in "${DISCERN_PACKAGES[@]}"; do
    if [[ "$(dpkg-query -W -f='${db:Status-Status}' "$pkg" 2>/dev/null || true)" != "installed" ]]; then
      missing+=("$pkg")
    fi
  done
  if ((${#missing[@]} == 0)); then
    return 0
  fi
  local sudo=()
  if [[ "$(id -u)" != 0 ]]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo=(sudo)
    else
      echo "setup: missing packages (${missing[*]}) and not root: install them, then rerun" >&2
      exit 1
    fi
  fi
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update
  "${sudo[@]}" apt-get install -y "${missing[@]}"
}

# clang with its sanitizer and libFuzzer runtimes (sanitize.sh, fuzz.sh): installs them as above
# when missing, then sets CXX_BIN and C_BIN (empty when no clang is found).
discern_find_clang() {
  DISCERN_PACKAGES+=(clang-14 libclang-rt-14-dev)
  discern_install_packages
  CXX_BIN="$(command -v clang++-14 || command -v clang++ || true)"
  C_BIN="$(command -v clang-14 || command -v clang || true)"
}

discern_configure() {
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
}

discern_setup() {
  discern_install_packages
  discern_configure
}
