#!/usr/bin/env bash
# Exit codes and --json of `discern intent` (tests/CMakeLists.txt, cli.intent.exit_codes), on a
# small built-in data set:
#   1. --time-limit 0 stops MILPs at their limit: exit 3 (some answer unknown) with a warning,
#      and the report is still written; the transit times print progress lines;
#   2. without gnuplot on PATH the figures are skipped: exit 0, a warning naming gnuplot, the
#      tables written, no picture;
#   3. --json prints one JSON object whose exit_code, identification counts and tables agree
#      with the program's exit code and with identification.csv.
# Usage: intent_exit_codes.sh DISCERN WORK
set -u
exe=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$exe" generate-highway -o "$work/data" --vehicles 36 --seed 5 --quiet >/dev/null || fail "generate-highway failed"
common=(intent --data "$work/data" --regions 2 --t-max 8)

# 1.
"$exe" "${common[@]}" -o "$work/limit" --no-figures --time-limit 0 --progress-seconds 0.001 >"$work/out.txt" 2>"$work/err.txt"
rc=$?
[[ $rc == 3 ]] || fail "--time-limit 0: exit $rc, expected 3: $(tail -3 "$work/err.txt")"
grep -q "warning: some MILP stopped at --time-limit" "$work/err.txt" || fail "no limit warning: $(tail -3 "$work/err.txt")"
[[ -s "$work/limit/report.md" ]] || fail "no report.md after a limit"
grep -q '^\[intent  *[0-9.]* s\] transit: N=2' "$work/err.txt" || fail "no progress line of the transit times"

# 2.
env PATH=/nonexistent "$exe" "${common[@]}" -o "$work/nognuplot" >"$work/out.txt" 2>"$work/err.txt"
rc=$?
[[ $rc == 0 ]] || fail "without gnuplot: exit $rc, expected 0: $(tail -3 "$work/err.txt")"
grep -q "warning: figures skipped: gnuplot" "$work/err.txt" || fail "no gnuplot warning: $(tail -3 "$work/err.txt")"
[[ -s "$work/nognuplot/table1.csv" ]] || fail "no table1.csv"
ls "$work/nognuplot" | grep -q '\.png$' && fail "a picture was written without gnuplot"

# 3.
"$exe" "${common[@]}" -o "$work/json" --no-figures --json --quiet >"$work/out.json" 2>"$work/err.txt"
rc=$?
python3 - "$work/out.json" "$work/json/identification.csv" "$rc" <<'PY' || fail "--json: see above"
import csv, json, sys
j = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
assert j["exit_code"] == int(sys.argv[3]), (j["exit_code"], sys.argv[3])
ident = j["identification"]
total = sum(ident[k] for k in ("correct", "ambiguous", "outside", "wrong"))
assert total == len(rows), (ident, len(rows))
assert len(j["table1"]) == 3 and len(j["table2"]) == 3, (len(j["table1"]), len(j["table2"]))
assert j["regions"] == [2]
PY
echo "intent exit codes: ok"
