#!/usr/bin/env bash
# `discern abstract eval` on model files with a key the format does not know or a key given
# twice (tests/CMakeLists.txt, cli.abstract.model_keys): exit 2, the key named with its path;
# the unchanged model is read (exit 0). The models are the one `discern abstract` writes with
# one line changed.
# Usage: model_keys.sh DISCERN SAMPLES.csv POINTS.csv WORK
set -u
exe=$1 samples=$2 points=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$exe" abstract "$samples" --inputs x --output y --eps-p-column eps_p --pieces 2 -o "$work/model.json" >/dev/null ||
  fail "abstract failed"
"$exe" abstract eval "$work/model.json" "$points" -o "$work/ok.csv" || fail "the unchanged model is refused"
check() {  # check NAME SED-EXPRESSION MESSAGE-REGEX
  sed "$2" "$work/model.json" >"$work/$1.json"
  cmp -s "$work/model.json" "$work/$1.json" && fail "$1: the edit changed nothing"
  "$exe" abstract eval "$work/$1.json" "$points" -o "$work/$1.csv" >/dev/null 2>"$work/err.txt"
  local rc=$?
  [[ $rc == 2 ]] || fail "$1: exit $rc, expected 2: $(cat "$work/err.txt")"
  grep -q -- "$3" "$work/err.txt" || fail "$1: message '$(cat "$work/err.txt")' does not match '$3'"
  [[ ! -e "$work/$1.csv" ]] || fail "$1: an output was written"
}
check unknown_parameter 's/^  "lipschitz": /  "lipschits": 1.0,\n&/' \
  "unknown_parameter.json: field 'parameters.lipschits': unknown field"
check duplicate_parameter 's/^  "margin": \(.*\),$/  "margin": \1,\n  "margin": 0.5,/' \
  "duplicate_parameter.json: field 'parameters.margin': duplicate key"
check unknown_region_key '0,/^   "E_lo": \[$/s//   "E_low": 1,\n   "E_lo": [/' \
  "unknown_region_key.json: field 'regions\[0\]\.E_low': unknown field"
echo "model keys: ok"
