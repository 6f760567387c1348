#!/usr/bin/env bash
# Bytes that are not UTF-8 in names, paths and arguments (tests/CMakeLists.txt, cli.raw_bytes):
#   1. a model whose path holds the Latin-1 byte 0xE9: `solve --json` prints the answer, the
#      byte as U+FFFD (EF BF BD) in "file";
#   2. a column name in Latin-1 for `abstract`: refused (exit 2, the model file needs UTF-8),
#      the option named, the byte escaped as \xe9, no model written;
#   3. binary garbage in an option value and as a subcommand name: exit 2, the message shows
#      the bytes escaped; stderr carries no control byte and no byte >= 0x80.
# Usage: raw_bytes.sh DISCERN DEMO.mps WORK
set -u
exe=$1 demo=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
clean_stderr() {  # no byte outside printable ASCII (and tab, newline) on stderr
  if LC_ALL=C grep -q $'[\x01-\x08\x0b-\x1f\x7f-\xff]' "$work/err.txt"; then
    fail "stderr of '$1' holds raw bytes: $(od -c "$work/err.txt" | head -5)"
  fi
}

# 1.
latin="$work/caf"$'\xe9'".mps"
cp "$demo" "$latin"
"$exe" solve "$latin" --json >"$work/out.json" 2>"$work/err.txt"
rc=$?
[[ $rc == 0 ]] || fail "solve on a Latin-1 path: exit $rc"
grep -q '"status": "optimal"' "$work/out.json" || fail "no status optimal: $(cat "$work/out.json")"
grep -q '"objective": 27' "$work/out.json" || fail "no objective 27: $(cat "$work/out.json")"
grep -q $'"file": ".*caf\xef\xbf\xbd\\.mps"' "$work/out.json" || fail "the path is not written with U+FFFD"

# 2.
printf 'caf\xe9,y\n0,0\n1,1\n2,4\n' >"$work/latin.csv"
"$exe" abstract "$work/latin.csv" --inputs $'caf\xe9' --output y -o "$work/latin.json" >"$work/out.txt" 2>"$work/err.txt"
rc=$?
[[ $rc == 2 ]] || fail "abstract with a Latin-1 column name: exit $rc, expected 2"
grep -q -- "--inputs.*caf\\\\xe9.*not UTF-8" "$work/err.txt" || fail "message: $(cat "$work/err.txt")"
[[ ! -e "$work/latin.json" ]] || fail "a model was written"
clean_stderr "abstract --inputs"

# 3.
"$exe" abstract "$work/latin.csv" --inputs x --output y -o "$work/x.json" --norm $'\x01\xff\x1b[31m' \
  >"$work/out.txt" 2>"$work/err.txt"
rc=$?
[[ $rc == 2 ]] || fail "--norm with garbage: exit $rc, expected 2"
grep -q -- '--norm.*\\x01\\xff\\x1b\[31m' "$work/err.txt" || fail "message: $(od -c "$work/err.txt" | head)"
clean_stderr "--norm garbage"
"$exe" $'\xff\x01bogus' >"$work/out.txt" 2>"$work/err.txt"
rc=$?
[[ $rc == 2 ]] || fail "garbage subcommand: exit $rc, expected 2"
grep -q "unknown subcommand '\\\\xff\\\\x01bogus'" "$work/err.txt" || fail "message: $(cat "$work/err.txt")"
clean_stderr "garbage subcommand"
echo "raw bytes: ok"
