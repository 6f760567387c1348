#!/usr/bin/env bash
# Fuzzes the file readers with libFuzzer: configures a clang build with
# AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer) and -DDISCERN_FUZZ=ON, builds
# the targets of fuzz/, seeds a corpus per target from the test files, replays the saved
# findings (fuzz/regressions/<target>/), then fuzzes each target for SECONDS (with the keyword
# dictionary fuzz/dicts/<name>.dict when there is one).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     default: 600 s each, every fuzz/fuzz_*.cpp
#
#   DISCERN_FUZZ_BUILD_DIR  build directory (default: build-fuzz, in the source tree); a build
#                           made by scripts/sanitize.sh (same flags) is reused as it is
#   DISCERN_JOBS            parallel build jobs (default: 2)
#   DISCERN_FUZZ_JOBS       targets fuzzed at the same time (default: 1)
#
# Per target it prints the seconds run, the executions, the corpus size and the findings.
# A finding (crash, UB, leak, timeout > 10 s, > 2 GB memory) is saved as
# BUILD/fuzz/findings/<target>/<kind>-<hash>; rerun one with `BUILD/fuzz/<target> FILE`, then
# copy it to fuzz/regressions/<target>/ once fixed (the test test_fuzz_regressions replays it).
# Exit code: 0 when no target found anything, 1 otherwise.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DISCERN_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
JOBS="${DISCERN_JOBS:-2}"
PARALLEL="${DISCERN_FUZZ_JOBS:-1}"

# The Debian packages of the build and clang with its sanitizer and libFuzzer runtimes
# (scripts/setup.sh installs missing ones).
source "$ROOT/scripts/setup.sh"
discern_find_clang
SECONDS_EACH="${1:-600}"
shift || true

if [[ -z "$CXX_BIN" ]]; then
  echo "fuzz: clang++ not found (Debian: apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 1
fi

if [[ ! -f "$BUILD/CMakeCache.txt" ]]; then
  SAN="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"
  CC="$C_BIN" CXX="$CXX_BIN" cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Sanitize \
    -DCMAKE_C_FLAGS="$SAN" -DCMAKE_CXX_FLAGS="$SAN" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DDISCERN_FUZZ=ON \
    -DDISCERN_BUILD_TESTS=OFF -DDISCERN_BUILD_BENCHMARKS=OFF -DDISCERN_STATIC_SUITESPARSE_CLI=OFF \
    >/dev/null
fi

if (($# > 0)); then
  TARGETS=("$@")
else
  TARGETS=()
  for src in "$ROOT"/fuzz/fuzz_*.cpp; do TARGETS+=("$(basename "$src" .cpp)"); done
fi
cmake --build "$BUILD" -j "$JOBS" --target "${TARGETS[@]}" >/dev/null

# ---- seeds: the test files of each reader --------------------------------------------------
# Raw strings R"(...)" of a test source, one file each, when the text matches REGEX.
seed_raw_strings() {  # seed_raw_strings SOURCE REGEX OUTDIR
  [[ -f "$1" ]] || return 0
  awk -v out="$3" -v re="$2" '
    { line = $0 }
    !inside && index(line, "R\"(") { inside = 1; text = ""; line = substr(line, index(line, "R\"(") + 3) }
    inside {
      end = index(line, ")\"")
      if (end) { text = text substr(line, 1, end - 1); inside = 0
                 if (text ~ re) { n++; printf "%s", text > (out "/raw_" n); close(out "/raw_" n) } }
      else text = text line "\n"
    }' "$1"
}

seed() {  # seed TARGET DIR: fills DIR with the seeds of TARGET
  local t="$1" dir="$2" f
  mkdir -p "$dir"
  if [[ -d "$ROOT/fuzz/seeds/${t#fuzz_}" ]]; then cp "$ROOT/fuzz/seeds/${t#fuzz_}"/* "$dir"/; fi
  case "$t" in
    fuzz_mps_reader)
      for f in "$ROOT"/data/*.mps "$ROOT"/tests/cli/*.mps "$ROOT"/tests/cli/malformed/*.mps \
               "$ROOT"/tests/core/data/*.mps "$ROOT"/../shared/data/sos/*.mps; do
        [[ -f "$f" ]] && cp "$f" "$dir/"
      done
      for f in afiro sc50a sc50b kb2 adlittle; do
        f="$ROOT/../shared/data/netlib/$f.mps.gz"
        [[ -f "$f" ]] && gzip -dc "$f" >"$dir/$(basename "$f" .gz)"
      done
      for f in p0033 flugpl; do
        f="$ROOT/../shared/data/miplib3/$f.mps.gz"
        [[ -f "$f" ]] && gzip -dc "$f" >"$dir/$(basename "$f" .gz)"
      done
      seed_raw_strings "$ROOT/tests/core/test_mps.cpp" "^(\\*|NAME|ROWS)" "$dir" ;;
    fuzz_lp_format_reader)
      for f in "$ROOT"/tests/cli/*.lp "$ROOT"/../shared/data/sos/findRoot.lp \
               "$ROOT"/../shared/data/sos/sparse2.lp; do
        [[ -f "$f" ]] && cp "$f" "$dir/"
      done
      seed_raw_strings "$ROOT/tests/core/test_mps.cpp" "(Subject To|Minimize|Maximize|\\\\ )" "$dir" ;;
    fuzz_samples_csv)
      # The first byte picks the columns (fuzz_samples_csv.hpp): 1 = x, y, eps_p; 2 = a, b, f.
      for f in "$ROOT"/tests/cli/abstract/*.csv; do
        case "$(head -1 "$f")" in
          a,b,f*) { printf '\002'; cat "$f"; } >"$dir/$(basename "$f")" ;;
          *)      { printf '\001'; cat "$f"; } >"$dir/$(basename "$f")" ;;
        esac
      done ;;
    fuzz_inclusion_model_json)
      # The model files of the `discern detect` / `invalidate` tests (good ones and bad ones).
      for f in "$ROOT"/tests/cli/discrimination/*.json; do
        [[ -f "$f" ]] && cp "$f" "$dir/"
      done ;;
    fuzz_highd_reader)
      # The three files of a recording, separated by form feeds (fuzz_highd_reader.hpp).
      for f in "$ROOT"/tests/apps/data/highd_*/*_tracks.csv; do
        [[ -f "$f" ]] || continue
        local p="${f%_tracks.csv}"
        [[ -f "${p}_tracksMeta.csv" && -f "${p}_recordingMeta.csv" ]] || continue
        { head -n 80 "$f"; printf '\f'; cat "${p}_tracksMeta.csv"; printf '\f'
          cat "${p}_recordingMeta.csv"; } >"$dir/$(basename "$(dirname "$f")")_$(basename "$p")"
      done ;;
  esac
  if [[ -d "$ROOT/fuzz/regressions/$t" ]]; then cp "$ROOT/fuzz/regressions/$t"/* "$dir"/ 2>/dev/null || true; fi
}

run_target() {  # run_target TARGET: one line of the summary in BUILD/fuzz/summary/TARGET
  local t="$1" exe corpus findings log
  exe="$(find "$BUILD/fuzz" -maxdepth 1 -name "$t" -type f -executable)"
  corpus="$BUILD/fuzz/corpus/$t"; findings="$BUILD/fuzz/findings/$t"; log="$BUILD/fuzz/logs/$t.log"
  rm -rf "$findings"; mkdir -p "$findings" "$BUILD/fuzz/logs" "$BUILD/fuzz/summary"
  seed "$t" "$corpus"
  # A dictionary of the format's keywords, if the target has one (fuzz/dicts/<name>.dict).
  local dict=() status=0 start end
  [[ -f "$ROOT/fuzz/dicts/${t#fuzz_}.dict" ]] && dict=(-dict="$ROOT/fuzz/dicts/${t#fuzz_}.dict")
  start=$(date +%s)
  # Replay the saved findings first (each must now pass), then fuzz.
  if [[ -d "$ROOT/fuzz/regressions/$t" ]] && compgen -G "$ROOT/fuzz/regressions/$t/*" >/dev/null; then
    "$exe" "$ROOT/fuzz/regressions/$t"/* >"$log.replay" 2>&1 || status=1
  fi
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$exe" "$corpus" "${dict[@]}" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
    -max_len=16384 -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1 || status=1
  end=$(date +%s)
  local execs found
  execs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')"
  found="$(find "$findings" -type f | wc -l)"
  printf '%-26s %6s s %12s runs %7s inputs %3s findings%s\n' "$t" "$((end - start))" "$execs" \
    "$(find "$corpus" -type f | wc -l)" "$found" "$([[ $status == 0 ]] || echo '  FAILED, see '"$log")" \
    >"$BUILD/fuzz/summary/$t"
  return "$status"
}

fail=0
running=0
for t in "${TARGETS[@]}"; do
  run_target "$t" &
  running=$((running + 1))
  if ((running >= PARALLEL)); then wait -n || fail=1; running=$((running - 1)); fi
done
while ((running > 0)); do wait -n || fail=1; running=$((running - 1)); done

echo "target                     seconds          runs  corpus    findings"
for t in "${TARGETS[@]}"; do cat "$BUILD/fuzz/summary/$t"; done
exit "$fail"
