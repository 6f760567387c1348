#!/usr/bin/env bash
# Sets up (Debian packages, Release build in build/) and runs the demo: the paper's case study,
# `discern intent` on the built-in synthetic highway (docs/intent.md). It writes the report
# folder intent_report/ (report.md with Tables I and II, table1.csv, table2.csv,
# identification.csv, parameters.json, fig1.{png,svg}, fig2.{png,svg}); a few minutes at most on
# 2 cores. Before it, the shipped LP data/demo.mps is solved and certified (a quick smoke test of
# the solver). Exit code: discern's (intent exits 1 if a held-out trajectory were identified wrongly).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

discern_setup
# The figures are drawn by gnuplot (Debian gnuplot-nox), installed like the other packages.
if ! command -v gnuplot >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1; then
  if [[ "$(id -u)" == 0 ]]; then
    apt-get -y install gnuplot-nox || { apt-get update && apt-get -y install gnuplot-nox; }
  else
    echo "demo: gnuplot is missing (apt-get install gnuplot-nox); the figures will be skipped" >&2
  fi
fi
cmake --build "$BUILD_DIR" --target discern -j "$JOBS"
cd "$ROOT"
echo "\$ discern solve data/demo.mps --verify"
"$BUILD_DIR/apps/discern" solve data/demo.mps --verify
echo "\$ discern intent --out intent_report"
"$BUILD_DIR/apps/discern" intent --out intent_report
