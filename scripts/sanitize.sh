#!/usr/bin/env bash
# Builds the whole test suite with AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer
# included) and runs it. Any report of a sanitizer fails the test that triggered it.
#
#   DISCERN_SANITIZE_BUILD_DIR  build directory (default: build-sanitize, in the source tree)
#   DISCERN_JOBS                parallel build and test jobs (default: 2)
#
# Kept cheap for CI: -O1 without debug information, no benchmarks, the CLI linked dynamically,
# no install test (it checks packaging, not code). With clang the same build also holds the
# libFuzzer targets of fuzz/ (-DDISCERN_FUZZ=ON), so scripts/fuzz.sh can reuse it
# (DISCERN_FUZZ_BUILD_DIR=build-sanitize); with only g++ it is a sanitizer build without them.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DISCERN_SANITIZE_BUILD_DIR:-$ROOT/build-sanitize}"
JOBS="${DISCERN_JOBS:-2}"

# The Debian packages of the build and clang with its sanitizer and libFuzzer runtimes
# (scripts/setup.sh installs missing ones).
source "$ROOT/scripts/setup.sh"
discern_find_clang

FUZZ=ON
if [[ -z "$CXX_BIN" ]]; then
  CXX_BIN="$(command -v g++)"; C_BIN="$(command -v gcc)"; FUZZ=OFF
fi
SAN="-O1 -g0 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"

start=$(date +%s)
CC="$C_BIN" CXX="$CXX_BIN" cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Sanitize \
  -DCMAKE_C_FLAGS="$SAN" -DCMAKE_CXX_FLAGS="$SAN" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DDISCERN_BUILD_BENCHMARKS=OFF -DDISCERN_STATIC_SUITESPARSE_CLI=OFF -DDISCERN_FUZZ="$FUZZ" \
  >/dev/null
cmake --build "$BUILD" -j "$JOBS"
built=$(date +%s)

cd "$BUILD"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --output-on-failure -j "$JOBS" -LE install
done_at=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((done_at - built)) s (ASan + UBSan, $CXX_BIN)"
