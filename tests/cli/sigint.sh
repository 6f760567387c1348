#!/usr/bin/env bash
# CLI tests of the limits of `discern solve`, run by ctest (tests/CMakeLists.txt):
#
#   sigint.sh interrupt DISCERN MODEL WORKDIR WAIT   SIGINT after WAIT seconds of a long solve
#   sigint.sh timelimit DISCERN MODEL WORKDIR LIMIT  --time-limit LIMIT
#
# interrupt: the run must end soon after the signal with exit 3 and "status": "interrupted" in
# its JSON; the --solution file exists only if a point is reported (a MILP incumbent), and then
# it is complete (one line per column); no temporary file is left behind.
# timelimit: exit 3, "status": "time_limit", and solve_seconds <= LIMIT + max(10 %, 0.5 s).
set -euo pipefail
mode="$1" exe="$2" model="$3" work="$4" arg="$5"
rm -rf "$work"
mkdir -p "$work"
out="$work/out.json" sol="$work/solution.txt"
fail() { echo "FAIL: $*" >&2; echo "--- stdout:" >&2; cat "$out" >&2 || true; exit 1; }
json_value() { grep -o "\"$1\": [^,}]*" "$out" | head -1 | sed 's/.*: //; s/"//g'; }

if [[ "$mode" == timelimit ]]; then
  rc=0
  "$exe" solve "$model" --time-limit "$arg" --json --log-level error >"$out" || rc=$?
  [[ $rc == 3 ]] || fail "exit code $rc, expected 3"
  [[ "$(json_value status)" == time_limit ]] || fail "status $(json_value status)"
  solve="$(json_value solve_seconds)"
  awk -v t="$solve" -v l="$arg" 'BEGIN { a = 0.1 * l; if (a < 0.5) a = 0.5; exit !(t <= l + a) }' ||
    fail "solve took $solve s for a limit of $arg s"
  echo "time limit $arg s: solve stopped after $solve s"
  exit 0
fi

"$exe" solve "$model" --json --log-level error --solution "$sol" >"$out" 2>"$work/err.txt" &
pid=$!
sleep "$arg"
kill -INT "$pid" 2>/dev/null || fail "the solve ended before the signal"
sent=$(date +%s.%N)
rc=0
wait "$pid" || rc=$?
took=$(awk -v a="$sent" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
[[ $rc == 3 ]] || fail "exit code $rc, expected 3 (stderr: $(cat "$work/err.txt"))"
[[ "$(json_value status)" == interrupted ]] || fail "status $(json_value status)"
[[ "$(json_value exit_code)" == 3 ]] || fail "exit_code in the JSON: $(json_value exit_code)"
awk -v t="$took" 'BEGIN { exit !(t <= 5) }' || fail "the run ended $took s after SIGINT"
objective="$(json_value objective)"
columns="$(json_value columns)"
if [[ "$objective" == null ]]; then
  [[ ! -e "$sol" ]] || fail "a solution file was written without a point"
else
  [[ -f "$sol" ]] || fail "objective $objective reported but no solution file"
  grep -q '^# status: interrupted' "$sol" || fail "solution file does not say interrupted"
  lines=$(grep -vc '^#' "$sol")
  [[ "$lines" == "$columns" ]] || fail "solution file has $lines values for $columns columns"
fi
leftover=$(find "$work" -name '*.tmp*' | wc -l)
[[ "$leftover" == 0 ]] || fail "temporary files left: $(find "$work" -name '*.tmp*')"
echo "interrupted after $arg s: exit 3 within $took s, objective $objective"
