#!/usr/bin/env bash
# Sets up (Debian packages, Release build in build/) and runs the demo: solves the shipped LP
# data/demo.mps and checks the result with the certificate checker. Exit code: discern's.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

discern_setup
cmake --build "$BUILD_DIR" --target discern -j "$JOBS"
cd "$ROOT"
echo "\$ discern solve data/demo.mps --verify"
"$BUILD_DIR/apps/discern" solve data/demo.mps --verify
