#!/usr/bin/env python3
"""The cost of solving from Python: discern.solve against `discern solve --json` on the Netlib
set, interleaved, the best of several repeats (the run least disturbed by other load).

    PYTHONPATH=build/python python3 benchmarks/python/python_overhead.py \\
        --exe build/apps/discern --netlib ../shared/data/netlib --repeats 3

Per problem: the program's wall time (a process start, reading, solving, the JSON), its own
read and solve seconds; discern.solve(path) (reading and solving) and discern.solve(model) on a
model read before, both timed around the call; the engine's seconds (result.seconds); and the
overhead of the call, solve(model) minus the engine's seconds (argument conversion, the worker
thread, the numpy copies of the result). Both sides must agree on the status, the objective
and the iterations (the same engine), else the row is flagged. Last, the fixed cost of a call:
discern.solve on a one-column LP, many times.
"""

import argparse
import json
import pathlib
import re
import statistics
import subprocess
import sys
import time

import discern


def cli_run(exe, path):
    start = time.perf_counter()
    proc = subprocess.run([exe, "solve", str(path), "--json", "--log-level", "quiet"], capture_output=True, text=True)
    wall = time.perf_counter() - start
    data = json.loads(proc.stdout)
    return wall, data


def python_runs(path, model):
    start = time.perf_counter()
    from_path = discern.solve(path, log_level="quiet")
    t_path = time.perf_counter() - start
    start = time.perf_counter()
    from_model = discern.solve(model, log_level="quiet")
    t_model = time.perf_counter() - start
    return t_path, t_model, from_model, from_path


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--exe", default="build/apps/discern", help="the discern program")
    parser.add_argument("--netlib", default="../shared/data/netlib", help="the Netlib folder")
    parser.add_argument("--filter", default=".", help="regular expression on the problem names")
    parser.add_argument("--max-bytes", type=int, default=200_000, help="skip files larger than this (gzip'd)")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()

    files = sorted(p for p in pathlib.Path(args.netlib).glob("*.mps.gz")
                   if re.search(args.filter, p.name) and p.stat().st_size <= args.max_bytes)
    print(f"{'problem':<10} {'rows':>6} {'cols':>6} {'iters':>6} {'cli wall':>9} {'cli read':>9} {'cli solve':>9} "
          f"{'py path':>9} {'py model':>9} {'engine':>9} {'overhead':>9}  (milliseconds, best of {args.repeats})")
    overheads, py_totals, cli_totals, mismatches = [], [], [], []
    for path in files:
        name = path.name.split(".")[0]
        model = discern.read_model(path)
        rows = {k: [] for k in ("cli_wall", "cli_read", "cli_solve", "py_path", "py_model", "engine")}
        for _ in range(args.repeats):  # interleaved: the machine's load hits both alike
            wall, data = cli_run(args.exe, path)
            t_path, t_model, r, r_path = python_runs(path, model)
            rows["cli_wall"].append(wall)
            rows["cli_read"].append(data["read_seconds"])
            rows["cli_solve"].append(data["solve_seconds"])
            rows["py_path"].append(t_path)
            rows["py_model"].append(t_model)
            rows["engine"].append(r.seconds)
        same = (data["status"] == r.status and data["iterations"] == r.iterations
                and (data["objective"] is None) == (r.objective is None)
                and (r.objective is None or abs(data["objective"] - r.objective) <= 1e-9 * (1 + abs(r.objective))))
        if not same:
            mismatches.append(name)
        med = {k: 1e3 * min(v) for k, v in rows.items()}
        overhead = med["py_model"] - med["engine"]
        overheads.append(overhead)
        py_totals.append(med["py_path"])
        cli_totals.append(med["cli_wall"])
        print(f"{name:<10} {model.num_rows:>6} {model.num_columns:>6} {r.iterations:>6} {med['cli_wall']:>9.2f} "
              f"{med['cli_read']:>9.2f} {med['cli_solve']:>9.2f} {med['py_path']:>9.2f} {med['py_model']:>9.2f} "
              f"{med['engine']:>9.2f} {overhead:>9.3f}{'' if same else '  MISMATCH'}")
    if not files:
        print("no problems found", file=sys.stderr)
        return 1
    print(f"\n{len(files)} problems: overhead of discern.solve(model) over the engine's time: median "
          f"{statistics.median(overheads):.3f} ms, max {max(overheads):.3f} ms; sum of discern.solve(path) "
          f"{sum(py_totals):.1f} ms against {sum(cli_totals):.1f} ms of program runs")
    print(f"status, objective and iterations equal on {len(files) - len(mismatches)} / {len(files)}"
          + (f" (differ: {', '.join(mismatches)})" if mismatches else ""))
    tiny = discern.Model.from_arrays([1.0], [[1.0]], [1.0], [2.0])
    calls = []
    for _ in range(500):
        start = time.perf_counter()
        discern.solve(tiny)
        calls.append(time.perf_counter() - start)
    print(f"one-column LP, 500 calls: best {1e6 * min(calls):.1f} us, median {1e6 * statistics.median(calls):.1f} us per call")
    return 1 if mismatches else 0


if __name__ == "__main__":
    sys.exit(main())
