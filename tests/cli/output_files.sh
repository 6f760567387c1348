#!/usr/bin/env bash
# Output files of every subcommand (tests/CMakeLists.txt, cli.output_files):
#   1. a user's file named like a fixed temporary name (OUT.tmp) beside each output is left
#      untouched, and no temporary file stays behind (the folder holds exactly what is expected);
#   2. an output path that names an input (also through "..", or a symbolic link) is refused
#      with exit 2, the message naming both, the input unchanged;
#   3. four runs writing the same output at once all succeed and leave one complete file.
# Usage: output_files.sh DISCERN SOURCE_DIR WORK   (SOURCE_DIR: the repository)
set -u
exe=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
run() {  # run EXPECTED_RC ARGS...: the program with its output in out.txt / err.txt
  local want=$1; shift
  "$exe" "$@" >"$work/out.txt" 2>"$work/err.txt"
  local rc=$?
  [[ $rc == "$want" ]] || fail "discern $* exited $rc, expected $want: $(cat "$work/err.txt")"
}
listing() { (cd "$1" && ls -A | LC_ALL=C sort | tr '\n' ' '); }
expect_listing() {  # expect_listing DIR "a b c "
  local got; got=$(listing "$1")
  [[ "$got" == "$2" ]] || fail "$1 holds '$got', expected '$2'"
}
demo=$src/data/demo.mps sin=$src/tests/cli/abstract/sin_noise.csv pts=$src/tests/cli/abstract/sin_points.csv
models=$src/tests/cli/discrimination/scalar_pair.json

# 1. Beside every output a user's OUT.tmp, which must survive.
mkdir -p "$work/files"
cd "$work/files" || fail "no work folder"
for f in demo.sol sin.json eval.csv; do echo "user data" >"$f.tmp"; done
run 0 solve "$demo" -o demo.sol
run 0 abstract "$sin" --inputs x --output y --eps-p-column eps_p -o sin.json
run 0 abstract eval sin.json "$pts" -o eval.csv
expect_listing . "demo.sol demo.sol.tmp eval.csv eval.csv.tmp sin.json sin.json.tmp "
for f in demo.sol sin.json eval.csv; do
  [[ "$(cat "$f.tmp")" == "user data" ]] || fail "$f.tmp was changed"
done
grep -q '^X1 4$' demo.sol || fail "demo.sol incomplete"
mkdir -p "$work/highway" && echo "user data" >"$work/highway/01_tracks.csv.tmp"
run 0 generate-highway -o "$work/highway" --vehicles 36 --seed 5
expect_listing "$work/highway" "01_recordingMeta.csv 01_tracks.csv 01_tracks.csv.tmp 01_tracksMeta.csv "
user_mps=detect_slow_fast_N2-1_T4_sos1.mps
mkdir -p "$work/mps" && echo "user data" >"$work/mps/$user_mps.tmp" && echo "user data" >"$work/mps/answers.csv.tmp"
run 0 detect "$models" --formulation sos1 --export-mps "$work/mps" --quiet
[[ -s "$work/mps/$user_mps" ]] || fail "no $user_mps written: $(listing "$work/mps")"
for f in "$user_mps.tmp" answers.csv.tmp; do
  [[ "$(cat "$work/mps/$f")" == "user data" ]] || fail "$f was changed"
done
[[ -z "$(cd "$work/mps" && ls -A | grep -v '\.mps$' | grep -v -x -e "$user_mps.tmp" -e answers.csv -e answers.csv.tmp)" ]] ||
  fail "temporary files left in the MPS folder: $(listing "$work/mps")"
mkdir -p "$work/report" && echo "user data" >"$work/report/report.md.tmp"
run 0 intent --data "$work/highway" --regions 2 --t-max 8 -o "$work/report" --no-figures --quiet
expect_listing "$work/report" "identification.csv parameters.json report.md report.md.tmp table1.csv table2.csv "

# 2. An output that is an input.
cp "$demo" "$work/in.mps" && cp "$sin" "$work/in.csv"
sum_before=$(cksum "$work/in.mps" "$work/in.csv" "$work/files/sin.json")
ln -sf "$work/in.mps" "$work/link.mps"
for out in "$work/in.mps" "$work/files/../in.mps" "$work/link.mps"; do
  run 2 solve "$work/in.mps" -o "$out"
  grep -q "output file is the input file" "$work/err.txt" || fail "solve -o $out: $(cat "$work/err.txt")"
done
run 2 abstract "$work/in.csv" --inputs x --output y -o "$work/in.csv"
grep -q "in\.csv: the output file is the input file '.*in\.csv'" "$work/err.txt" || fail "abstract: $(cat "$work/err.txt")"
run 2 abstract eval "$work/files/sin.json" "$pts" -o "$work/files/sin.json"
grep -q "sin\.json: the output file is the input file" "$work/err.txt" || fail "eval: $(cat "$work/err.txt")"
[[ "$(cksum "$work/in.mps" "$work/in.csv" "$work/files/sin.json")" == "$sum_before" ]] || fail "an input was changed"

# 3. Four runs, one output.
for k in 1 2 3 4; do "$exe" solve "$demo" -o "$work/same.sol" >/dev/null 2>"$work/err$k.txt" & done
ok=1
for k in 1 2 3 4; do wait -n || ok=0; done
[[ $ok == 1 ]] || fail "a concurrent run failed: $(cat "$work"/err?.txt)"
[[ "$(grep -c '^X' "$work/same.sol")" == 4 ]] || fail "same.sol is incomplete"
[[ "$(ls -A "$work" | grep -c 'same\.sol')" == 1 ]] || fail "temporary files left: $(ls -A "$work")"
echo "output files: ok"
