#!/usr/bin/env python3
"""Fig. 1 of the paper from the Python API: the abstraction of f^c (the lateral position p_y as
a function of p_x, v_x, v_y) of Model I (left lane change) along p_x, in a slice at the median
v_x and v_y of the data: the training samples, the data-driven bounds f_lo_D, f_up_D of
Prop. 1 and the piecewise affine band f_lo_pwa, f_up_pwa of Alg. 3.

    PYTHONPATH=build/python python3 examples/python/fig1_abstraction.py --out fig1.png
    PYTHONPATH=build/python python3 examples/python/fig1_abstraction.py --vehicles 60 --regions 2

The data and the abstraction are those of `discern intent` (docs/intent.md) with the same options.
"""


import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from intent_args import run_from_command_line


def main():
    run, args = run_from_command_line(__doc__, "fig1.png")
    f_c = run["abstractions"]["I"]["p_y"]
    a = f_c["abstractions"][0]
    q, p = f_c["q"], f_c["p"]  # raw training samples: q = (p_x, v_x, v_y), p = p_y
    median = np.median(q, axis=0)
    p_x = np.linspace(q[:, 0].min(), q[:, 0].max(), 600)
    points = np.column_stack([p_x, np.full_like(p_x, median[1]), np.full_like(p_x, median[2])])
    bounds = a.eval(points)
    print(f"{a}: soundness {a.soundness['ok']} (largest violation {a.soundness['max_violation']:.3g})")

    fig, ax = plt.subplots(figsize=(8, 5))
    ax.plot(q[:, 0], p, ".", ms=2, color="0.55", label="training samples (all v_x, v_y)")
    ax.fill_between(p_x, bounds["f_lo_pwa"], bounds["f_up_pwa"], color="tab:blue", alpha=0.25,
                    label="piecewise affine band")
    ax.plot(p_x, bounds["f_up_d"], color="tab:red", lw=1, label="f_up_D")
    ax.plot(p_x, bounds["f_lo_d"], color="tab:green", lw=1, label="f_lo_D")
    for region in a.raw_regions:
        ax.axvline(region["lo"][0], color="0.8", lw=0.5)
    ax.set_xlabel("p_x (m)")
    ax.set_ylabel("p_y (m)")
    ax.set_title(f"Fig. 1: f^c of Model I, N = {args.regions}, slice at v_x = {median[1]:.2f} m/s, "
                 f"v_y = {median[2]:.2f} m/s", fontsize=10)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
