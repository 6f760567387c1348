#!/usr/bin/env python3
"""Fig. 2 of the paper from the Python API: for one held-out test trajectory of each intent,
top: its lateral position p_y(t) with its own model's f^c band along it; bottom: the flags of
Algorithm 4 for the three models over time (1 consistent, 0 invalidated: Theorem 2 on all the
data so far). The trajectory is identified once every other model's flag is 0 (Table II).

    PYTHONPATH=build/python python3 examples/python/fig2_invalidation.py --out fig2.png
    PYTHONPATH=build/python python3 examples/python/fig2_invalidation.py --vehicles 60 --regions 2

The data, models and flags are those of `discern intent` (docs/intent.md) with the same options.
"""


import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from intent_args import run_from_command_line

TITLES = {"I": "left lane change", "II": "right lane change", "III": "lane keeping"}


def main():
    run, args = run_from_command_line(__doc__, "fig2.png")
    dt = run["dt"]
    fig, axes = plt.subplots(2, 3, figsize=(14, 7), sharex="col")
    for k, trace in enumerate(run["online"]):
        model = trace["model"]
        states = trace["states"]  # p_x, v_x, p_y, v_y per step
        t = dt * np.arange(states.shape[0])
        band = run["abstractions"][model]["p_y"]["abstractions"][0].eval(states[:, [0, 1, 3]])
        top, bottom = axes[0, k], axes[1, k]
        top.fill_between(t, band["f_lo_pwa"], band["f_up_pwa"], color="tab:blue", alpha=0.3, label="f^c band")
        top.plot(t, states[:, 2], color="navy", lw=2, label="p_y")
        top.set_title(f"Model {model} ({TITLES[model]}) test trajectory", fontsize=10)
        top.set_ylabel("p_y (m)")
        top.legend(loc="lower right", fontsize=8)
        flags = trace["flags"][0]
        for l, (name, offset) in enumerate((("I", 0.04), ("II", 0.0), ("III", -0.04))):
            bottom.step(t, flags[l] + offset, where="post", lw=2, label=f"Flag {name}")
        at = trace["identified_at"][0]
        if at is not None:
            bottom.axvline(at * dt, color="0.5", ls="--", lw=1)
        bottom.set_ylim(-0.1, 1.3)
        bottom.set_xlabel("t (s)")
        bottom.set_ylabel("flag")
        bottom.set_title(f"flags, identified at {'-' if at is None else f'{at * dt:.1f} s'}", fontsize=10)
        bottom.legend(loc="upper right", fontsize=8)
        print(f"Model {model}: t_max = {at} steps, own model flag at the end {flags[['I', 'II', 'III'].index(model), -1]}")
    fig.suptitle(f"Fig. 2: test trajectories with their model's f^c band (N = {args.regions}) and the flags of Alg. 4")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
