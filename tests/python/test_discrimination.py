"""discern.detect and discern.invalidate: T = 4 on the scalar example of
docs/inclusion-model-json.md (by hand: a common behaviour of length T needs
(T - 1)(1 - 2 w) <= 4 v), the same T for other noise bounds from the formula, and the flags of
`discern invalidate` on the same files."""

import math

import numpy as np
import pytest

import discern


def scalar_pair(w=0.1, v=0.5):
    """x+ = x + 1 (two regions on [0, 100]) and x+ = x + 2 (one region), |w_t| <= w, y = x + v_t, |v_t| <= v."""
    box = lambda r: (np.array([-r]), np.array([r]))
    one = np.array([[1.0]])
    region = lambda hi, lo, h: dict(S=[[1.0], [-1.0]], beta=[hi, -lo], A_lo=one, h_lo=[h], A_up=one, h_up=[h])
    slow = discern.InclusionModel("slow", one, box(w), box(v), [region(50, 0, 1.0), region(100, 50, 1.0)],
                                  states=["x"], outputs=["y"])
    fast = discern.InclusionModel("fast", one, box(w), box(v), [region(100, 0, 2.0)], states=["x"], outputs=["y"])
    return [slow, fast]


def detection_time_by_hand(w, v):
    """The two models' successors differ by 1 per step up to 2 w of noise, the outputs can hide
    2 v each: a common behaviour of length T exists iff (T - 1)(1 - 2 w) <= 4 v."""
    return math.floor(4 * v / (1 - 2 * w)) + 2


@pytest.mark.parametrize("formulation", ["auto", "sos1", "bigm", "hull"])
@pytest.mark.parametrize("search", ["bisect", "linear"])
def test_detect_scalar_example(source_dir, formulation, search):
    models = discern.load_inclusion_models(source_dir / "data" / "scalar_pair.json")
    r = discern.detect(models, pair=(0, 1), t_max=16, formulation=formulation, search=search)
    assert r.detected and r.T == 4 and r.minimal
    assert (r.name_a, r.name_b) == ("slow", "fast")
    answers = {t["T"]: t["answer"] for t in r.tries}
    assert answers[4] == "infeasible" and answers[3] == "feasible"


@pytest.mark.parametrize("w, v", [(0.1, 0.5), (0.1, 0.3), (0.1, 0.7), (0.2, 0.5), (0.05, 1.1)])
def test_detect_follows_the_formula(w, v):
    r = discern.detect(scalar_pair(w, v), t_max=64)
    assert r.detected and r.minimal
    assert r.T == detection_time_by_hand(w, v)


def test_models_from_arrays_equal_the_json_file(source_dir, tmp_path):
    """The arrays of the example give the file's models: same JSON, and the JSON round trip keeps T."""
    ours = scalar_pair()
    theirs = discern.load_inclusion_models(source_dir / "data" / "scalar_pair.json")
    for a, b in zip(ours, theirs):
        assert a.name == b.name and np.array_equal(a.C, b.C) and len(a.regions) == len(b.regions)
        for ra, rb in zip(a.regions, b.regions):
            for key in ra:
                assert np.array_equal(ra[key], rb[key]), key
        assert np.array_equal(a.domain["lo"], b.domain["lo"]) and np.array_equal(a.domain["hi"], b.domain["hi"])
    text = discern.inclusion_models_to_json(ours)
    again = discern.inclusion_models_from_json(text)
    assert discern.detect(again).T == 4
    discern.save_inclusion_models(tmp_path / "pair.json", ours)
    assert discern.detect(str(tmp_path / "pair.json")).T == 4


def test_detect_all_and_t_max(source_dir):
    path = source_dir / "data" / "scalar_pair.json"
    all_pairs = discern.detect_all(path)
    assert [(p.a, p.b, p.T) for p in all_pairs] == [(0, 1, 4)]
    short = discern.detect(path, t_max=3)
    assert not short.detected and short.T is None and short.t_max == 3
    lines = []
    discern.detect(path, progress=lines.append)
    assert lines and all(line.startswith("pair slow/fast T=") for line in lines)


@pytest.mark.parametrize("mode", [["--window", "4"], ["--all-data"], []])
def test_invalidate_flags_equal_the_command_line(cli, source_dir, mode):
    models_file = source_dir / "data" / "scalar_pair.json"
    trajectory_file = source_dir / "data" / "fast_trajectory.csv"
    theirs = cli.json("invalidate", models_file, trajectory_file, *mode, "--quiet")
    table = np.genfromtxt(trajectory_file, delimiter=",", names=True)
    keywords = dict(window=int(mode[1])) if mode[:1] == ["--window"] else dict(all_data=mode == ["--all-data"])
    for y in (table["y"], {"y": table["y"], "t": table["t"]}):  # an array, or columns by name
        ours = discern.invalidate(models_file, y, **keywords)
        assert ours.names == [m["name"] for m in theirs["models"]]
        assert ours.flags.tolist() == [m["flags"] for m in theirs["models"]]
        assert ours.t_max == [m["t_max"] for m in theirs["models"]]
    # By hand (docs/inclusion-model-json.md): slow is invalidated at t = 2, fast never.
    assert ours.t_max == [2, None]


def test_invalidate_missing_measurements():
    """A NaN output is not measured. With y_1..y_3 missing the slow model is consistent until
    y_4 = 9: x_4 >= 8.5 but x_4 <= x_0 + 4 (1 + 0.1) <= 1.5 + 4.4 (by hand), so t_max = 4."""
    y = 1 + 2 * np.arange(10.0)
    y[1:4] = np.nan
    r = discern.invalidate(scalar_pair(), y, all_data=True)
    assert r.flags[1].tolist() == [1] * 10
    assert r.t_max[0] == 4
