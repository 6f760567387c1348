"""discern.intent.run against `discern intent` with the same options: the same Tables I and II and
the same identification (every column but the times), and the report folder written alike."""

import csv

import numpy as np
import pytest

import discern

# The fixed partition with Prop. 2's sigma and no comparison beside: the options reach both
# sides alike, and the run stays short (the domain transit times of refined models are slow).
OPTIONS = dict(regions=(2,), vehicles=30, t_max=40, seed=3, pieces=True, shift="prop2", paper_comparison=False)
CLI_ARGS = ["--regions", "2", "--vehicles", "30", "--t-max", "40", "--seed", "3", "--pieces", "--shift", "prop2",
            "--no-paper-comparison", "--no-figures", "--quiet"]
TIMES = {"cpu_seconds", "paper_cpu_seconds"}


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def as_text(value):
    """A value of the Python tables written as the CSV files write it."""
    if value is None:
        return "-1"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, list):
        return "+".join(value) if value else "none"
    return str(value)


@pytest.fixture(scope="module")
def runs(cli, tmp_path_factory):
    folder = tmp_path_factory.mktemp("intent")
    proc = cli.run("intent", *CLI_ARGS, "--out", folder / "cli", check=False)
    assert proc.returncode in (0, 1), proc.stderr  # 1: a held-out trajectory lost its own model
    python = discern.intent.run(out=folder / "python", figures=False, **OPTIONS)
    return folder, python


def test_tables_equal_the_command_line(runs):
    folder, python = runs
    for table, name, keys in (("table1", "table1.csv", ["pair", "regions", "T", "detected", "minimal",
                                                        "transit_steps", "transit_bounded", "milps", "paper_T"]),
                              ("table2", "table2.csv", ["model", "regions", "t_max", "own_model_consistent",
                                                        "paper_t_max"])):
        theirs = read_rows(folder / "cli" / name)
        ours = python[table]
        assert len(ours) == len(theirs) == 3
        for row, csv_row in zip(ours, theirs):
            for key in keys:
                assert as_text(row[key]) == csv_row[key], (table, key)
    theirs = read_rows(folder / "cli" / "identification.csv")
    assert len(python["identification"]) == len(theirs) > 0
    for row, csv_row in zip(python["identification"], theirs):
        for key in ("vehicle", "first_frame", "true_model", "regions", "valid_models", "verdict",
                    "own_model_reason", "steps", "steps_inside_own_domain", "steps_edge_own_domain",
                    "steps_outside_own_domain", "models_covering", "failure_step"):
            assert as_text(row[key]) == csv_row[key], key
        for model in ("I", "II", "III"):
            assert row["reasons"][model] == csv_row["reason_" + model], model


def test_report_folder_and_results(runs):
    folder, python = runs
    for name in ("report.md", "table1.csv", "table2.csv", "identification.csv", "parameters.json"):
        assert (folder / "python" / name).exists(), name
    assert read_rows(folder / "python" / "table1.csv")[0]["T"] == read_rows(folder / "cli" / "table1.csv")[0]["T"]
    assert "TABLE I" in python["report"] and python["regions"] == [2]
    # The Table II flags: each trace has a flag row per model and step; t_max is the first 0.
    for trace, row in zip(python["online"], python["table2"]):
        flags = trace["flags"][0]
        assert flags.shape == (3, trace["states"].shape[0])
        others = [l for l in range(3) if l != ["I", "II", "III"].index(trace["model"])]
        first_zero = [int(np.argmax(flags[l] == 0)) if (flags[l] == 0).any() else None for l in others]
        expected = None if None in first_zero else max(first_zero)
        assert row["t_max"] == expected
    # The models of Table I detect again from Python with the T of the table (pair I&II, N = 2).
    models = python["models"][0]
    row = python["table1"][0]
    if row["detected"] and row["minimal"]:
        assert discern.detect(models, pair=(0, 1), t_max=40, formulation="sos1").T == row["T"]


def test_abstractions_of_the_pipeline(runs):
    _, python = runs
    f_c = python["abstractions"]["I"]["p_y"]
    assert f_c["inputs"] == ["p_x", "v_x", "v_y"]
    a = f_c["abstractions"][0]
    assert a.soundness["ok"] and a.input_names == ["p_x", "v_x", "v_y"]
    e = a.eval(f_c["q"])
    inside = ~np.isnan(e["f_lo_pwa"])
    # The sandwich (15) at the training samples (raw units) of the domain.
    assert inside.mean() > 0.9
    assert np.all(e["f_lo_d"] <= e["f_up_d"] + 1e-9)
    assert np.all(e["f_lo_pwa"][inside] <= e["f_lo_d"][inside] + 1e-9)
    assert np.all(e["f_up_d"][inside] <= e["f_up_pwa"][inside] + 1e-9)


def test_bad_intent_options():
    with pytest.raises(TypeError):
        discern.intent.run(regionz=2)
    with pytest.raises(discern.InputError, match="split_states"):
        discern.intent.run(split_states=["q_x"])
    with pytest.raises(discern.InputError, match="no_such_highd"):
        discern.intent.run(data="/nonexistent/no_such_highd")
