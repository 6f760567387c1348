#!/usr/bin/env bash
# Sets up (Debian packages, Release build in build/), builds everything including the tests,
# and runs the whole test suite with ctest.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

discern_setup
cmake --build "$BUILD_DIR" -j "$JOBS"
cd "$BUILD_DIR"
ctest --output-on-failure -j "$JOBS"
