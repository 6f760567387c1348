#!/usr/bin/env python3
"""Watch the dual simplex: the objective and the primal infeasibility of every iteration of a
solve, from discern's on_iteration hook, drawn with matplotlib.

    PYTHONPATH=build/python python3 examples/python/watch_dual_simplex.py
    PYTHONPATH=build/python python3 examples/python/watch_dual_simplex.py ../shared/data/netlib/afiro.mps.gz

Without a file it solves a random LP. In the dual simplex the basic solution is primal
infeasible until the end while its objective (the dual objective) rises to the optimum; the
primal simplex clean-up after it, if any, keeps feasibility and lowers the objective.
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import discern


def random_lp(m=40, n=60, seed=1):
    rng = np.random.default_rng(seed)
    A = rng.uniform(-1, 1, (m, n)) * (rng.uniform(size=(m, n)) < 0.3)
    x0 = rng.uniform(0, 1, n)
    return discern.Model.from_arrays(rng.uniform(-1, 1, n), A, A @ x0 - 0.5, A @ x0 + 0.5, 0.0, 2.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("model", nargs="?", help="an MPS or LP file (default: a random LP)")
    parser.add_argument("--out", default="watch_dual_simplex.png", help="the picture to write")
    args = parser.parse_args()

    model = discern.read_model(args.model) if args.model else random_lp()
    path = []
    # presolve off: the entering and leaving variables are the model's own (j < n a column,
    # n + i the logical of row i); no cost perturbation: the objective path ends exactly at the optimum.
    r = discern.solve(model, presolve=False, perturb_costs=False, on_iteration=path.append, verify=True)
    print(f"{model}: {r.status}, objective {r.objective}, {r.iterations} iterations, verified {r.verified}")
    print(f"{'it':>4} {'method':<13} {'entering':>8} {'leaving':>8} {'step':>11} {'objective':>16} {'primal inf':>11}")
    for p in path[:10] + (path[-3:] if len(path) > 13 else path[10:]):
        print(f"{p.iteration:>4} {p.method:<13} {p.entering:>8} {p.leaving:>8} {p.step:>11.4g} "
              f"{p.objective:>16.10g} {p.primal_infeasibility:>11.4g}")

    its = np.array([p.iteration for p in path])
    obj = np.array([p.objective for p in path])
    inf = np.array([p.primal_infeasibility for p in path])
    methods = np.array([p.method for p in path])
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for method, colour in (("dual_phase1", "tab:orange"), ("dual_phase2", "tab:blue"),
                           ("primal_phase1", "tab:purple"), ("primal_phase2", "tab:green")):
        sel = methods == method
        if sel.any():
            top.plot(its[sel], obj[sel], ".", color=colour, label=method.replace("_", " "))
            bottom.semilogy(its[sel], np.maximum(inf[sel], 1e-12), ".", color=colour)
    if r.objective is not None:
        top.axhline(r.objective, color="black", lw=0.8, ls="--", label="optimum")
    top.set_ylabel("objective of the basic solution")
    top.legend()
    bottom.set_ylabel("sum of primal infeasibilities")
    bottom.set_xlabel("iteration")
    top.set_title(f"{model.name or 'random LP'}: {model.num_rows} rows, {model.num_columns} columns")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
