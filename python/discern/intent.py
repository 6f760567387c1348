"""The paper's case study (Sec. V) from Python: the pipeline of `discern intent` (docs/intent.md)
returning Tables I and II and the identification as lists of dicts.

    import discern
    r = discern.intent.run(regions=(2,), vehicles=60)
    for row in r["table1"]:
        print(row["pair"], row["regions"], row["T"], row["transit_steps"])
"""

import os
import shutil
import tempfile

from ._discern import _intent_run


def run(out=None, data=None, regions=(2, 3, 4), *, seed=None, vehicles=None, split_states=None,
        dt=None, before=None, length=None, pos_noise=None, vel_noise=None, py_relation=None,
        a_relation=None, test_fraction=None, max_train=None, max_test=None, norm=None,
        delta_q=None, resolution=None, margin=None, lipschitz_factor=None, w_pos=None, w_vel=None,
        t_max=None, formulation=None, online_window=None, milp_time_limit=None, export_mps=None,
        threads=None, figures=None, shift=None, pieces=None, max_regions=None, band_ratio=None,
        data_margin=None, local_lipschitz=None, paper_comparison=None, progress=None):
    """Runs the driver intent pipeline: data, windows, samples, abstractions for each number of
    regions N, inclusion models, T-detectability of every pair with its transit time (Table I),
    invalidation of one held-out trajectory per intent (Table II), identification of every
    held-out trajectory.

    out: the report folder of `discern intent --out` (report.md, the CSV tables, parameters.json,
    the gnuplot figures unless figures=False); None writes no report (the built-in data go to a
    temporary folder). data: highD folders or files (None: the built-in synthetic highway).
    Every other option is the `discern intent` option of the same name (--split-states p_x,v_x
    is split_states=["p_x", "v_x"]; the flags --pieces, --local-lipschitz are pieces=True,
    local_lipschitz=True; --no-paper-comparison is paper_comparison=False); None keeps its
    default. progress: a callable receiving the
    progress lines. The GIL is released; Ctrl-C stops at the next progress line and raises
    KeyboardInterrupt.

    Returns a dict: table1, table2, identification (lists of dicts with the columns of
    table1.csv, table2.csv, identification.csv), online (per intent: the test trajectory's
    states, each model's flags per N), abstractions (per model I, II, III and function a_x, a_y,
    p_y: the raw samples and a discern.Abstraction per N), models (per N the three
    InclusionModels), regions, dt, data_source, stages, and with out the report text and
    whether every held-out trajectory kept its own model (sound).
    """
    options = dict(seed=seed, vehicles=vehicles, split_states=split_states, dt=dt, before=before,
                   length=length, pos_noise=pos_noise, vel_noise=vel_noise,
                   py_relation=py_relation, a_relation=a_relation, test_fraction=test_fraction,
                   max_train=max_train, max_test=max_test, norm=norm, delta_q=delta_q,
                   resolution=resolution, margin=margin, lipschitz_factor=lipschitz_factor,
                   w_pos=w_pos, w_vel=w_vel, t_max=t_max, formulation=formulation,
                   online_window=online_window, milp_time_limit=milp_time_limit,
                   export_mps=None if export_mps is None else os.fspath(export_mps),
                   threads=threads, figures=figures, shift=shift, pieces=pieces,
                   max_regions=max_regions, band_ratio=band_ratio, data_margin=data_margin,
                   local_lipschitz=local_lipschitz, paper_comparison=paper_comparison)
    options["regions"] = list(regions)
    if data is not None:
        options["data"] = [os.fspath(d) for d in ([data] if isinstance(data, (str, os.PathLike)) else data)]
    if out is not None:
        options["out"] = os.fspath(out)
        return _intent_run(options, True, progress)
    scratch = tempfile.mkdtemp(prefix="discern_intent_")
    try:
        options["out"] = scratch
        return _intent_run(options, False, progress)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
