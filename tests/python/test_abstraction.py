"""discern.abstract and discern.Abstraction against the command line: the same model file gives
the same bounds in Python as in `discern abstract eval` (to 1e-12), a model built in Python
equals the one `discern abstract` builds from the same samples, and the data-driven bounds
equal Prop. 1 computed here by brute force."""

import numpy as np
import pytest

import discern

CASES = {
    # name: samples, points, inputs, output, python keywords, command-line arguments
    "sin_inf": ("sin_noise.csv", "sin_points.csv", ["x"], "y",
                dict(eps_p="eps_p", pieces=[4], resolution=0.05),
                ["--eps-p-column", "eps_p", "--pieces", "4", "--resolution", "0.05"]),
    "sin_2_one_shot": ("sin_noise.csv", "sin_points.csv", ["x"], "y",
                       dict(eps_p="eps_p", norm="2", pieces=[4], resolution=0.05, one_shot=True),
                       ["--eps-p-column", "eps_p", "--norm", "2", "--pieces", "4", "--resolution", "0.05", "--one-shot"]),
    "xcosy": ("xcosy_noise.csv", "xcosy_points.csv", ["a", "b"], "f",
              dict(eps_p=0.01, delta_q=0.01, pieces=[3, 3], resolution=0.1, margin=0.1),
              ["--eps-p", "0.01", "--delta-q", "0.01", "--pieces", "3,3", "--resolution", "0.1", "--margin", "0.1"]),
}


def read_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def columns(table, names):
    return np.column_stack([table[n] for n in names])


def build(source_dir, case):
    samples, points, inputs, output, kw, _ = CASES[case]
    folder = source_dir / "tests" / "cli" / "abstract"
    data = read_csv(folder / samples)
    kw = dict(kw)
    eps_p = kw.pop("eps_p")
    eps_p = data[eps_p] if isinstance(eps_p, str) else eps_p
    a = discern.abstract(columns(data, inputs), data[output], eps_p=eps_p, input_names=inputs, output_name=output,
                         **kw)
    return a, columns(read_csv(folder / points), inputs), folder


def cli_eval(cli, model, points_file, out):
    cli.run("abstract", "eval", model, points_file, "-o", out)
    return read_csv(out)


def assert_same(python, table, tol=1e-12):
    for key in ("f_lo_pwa", "f_lo_d", "f_up_d", "f_up_pwa"):
        ours, theirs = python[key], table[key]
        assert np.array_equal(np.isnan(ours), np.isnan(theirs)), key
        ok = ~np.isnan(ours)
        assert np.all(np.abs(ours[ok] - theirs[ok]) <= tol * (1 + np.abs(theirs[ok]))), key


@pytest.mark.parametrize("case", sorted(CASES))
def test_eval_equals_the_command_line_on_the_saved_model(cli, source_dir, tmp_path, case):
    a, points, folder = build(source_dir, case)
    assert a.soundness["ok"], a.soundness
    a.save(tmp_path / "model.json")
    table = cli_eval(cli, tmp_path / "model.json", folder / CASES[case][1], tmp_path / "bounds.csv")
    assert_same(a.eval(points), table)
    # The file read back in Python gives the same bounds again.
    assert_same(discern.load_abstraction(tmp_path / "model.json").eval(points), table)


@pytest.mark.parametrize("case", sorted(CASES))
def test_python_builds_the_model_of_the_command_line(cli, source_dir, tmp_path, case):
    samples, points_file, inputs, output, _, args = CASES[case]
    cli.run("abstract", source_dir / "tests" / "cli" / "abstract" / samples, "--inputs", ",".join(inputs),
            "--output", output, *args, "-o", tmp_path / "cli.json")
    theirs = discern.load_abstraction(tmp_path / "cli.json")
    ours, points, folder = build(source_dir, case)
    assert ours.lipschitz == pytest.approx(theirs.lipschitz, rel=1e-12)
    assert len(ours.regions) == len(theirs.regions)
    for r, s in zip(ours.regions, theirs.regions):
        for key in ("lo", "hi", "E_lo", "E_up", "beta"):
            assert np.allclose(r[key], s[key], rtol=1e-12, atol=1e-12), key
        for key in ("F_lo", "F_up", "sigma", "shift_up", "shift_lo", "theta"):
            assert r[key] == pytest.approx(s[key], rel=1e-12, abs=1e-12), key
    table = cli_eval(cli, tmp_path / "cli.json", folder / points_file, tmp_path / "bounds.csv")
    assert_same(ours.eval(points), table)


def prop1_bounds(a, points):
    """f_lo_D and f_up_D of Prop. 1 (eq. (2)) by brute force over the pre-processed samples:
    f_up_D(q) = min_j p_j + eps_t,j + L ||q - q_j||,  f_lo_D(q) = max_j p_j - eps_t,j - L ||q - q_j||,
    eps_t,j = eps_p,j + (L + 1) eps_q,j, in scaled inputs."""
    s = a.samples
    L = a.lipschitz
    eps_t = s["eps_p"] + (L + 1) * s["eps_q"]
    scaled = (points - a.scaling["offset"]) / a.scaling["scale"]
    order = {"inf": np.inf, "1": 1, "2": 2}[a.norm]
    dist = np.linalg.norm(scaled[:, None, :] - s["q"][None, :, :], ord=order, axis=2)
    return np.max(s["p"] - eps_t - L * dist, axis=1), np.min(s["p"] + eps_t + L * dist, axis=1)


@pytest.mark.parametrize("case", sorted(CASES))
def test_data_driven_bounds_are_proposition_1(source_dir, case):
    a, points, _ = build(source_dir, case)
    lo, up = prop1_bounds(a, points)
    e = a.eval(points)
    assert np.allclose(e["f_lo_d"], lo, rtol=1e-12, atol=1e-12)
    assert np.allclose(e["f_up_d"], up, rtol=1e-12, atol=1e-12)


def test_sandwich_inside_the_domain(source_dir):
    """f_lo_pwa <= f_lo_d <= f_up_d <= f_up_pwa (15) at random points of every region."""
    a, _, _ = build(source_dir, "xcosy")
    rng = np.random.default_rng(7)
    for region in a.raw_regions:
        pts = rng.uniform(region["lo"], region["hi"], size=(200, a.dim))
        e = a.eval(pts)
        inside = ~np.isnan(e["f_lo_pwa"])
        assert inside.mean() > 0.99
        assert np.all(e["f_lo_pwa"][inside] <= e["f_lo_d"][inside] + 1e-9)
        assert np.all(e["f_lo_d"] <= e["f_up_d"] + 1e-9)
        assert np.all(e["f_up_d"][inside] <= e["f_up_pwa"][inside] + 1e-9)


def test_abstract_options_and_errors():
    x = np.linspace(0, 1, 50)
    with pytest.raises(TypeError, match="frobnicate"):
        discern.abstract(x, x, frobnicate=1)
    with pytest.raises(discern.InputError, match="pieces"):
        discern.abstract(np.column_stack([x, x]), x, pieces=[2, 2, 2])
    with pytest.raises(discern.InputError, match="'p'"):
        discern.abstract(x, x[:10])
    with pytest.raises(discern.InputError, match="norm|inf"):
        discern.abstract(x, x, norm="3")
    a = discern.abstract(x, 2 * x, lipschitz=2.0, pieces=2)
    assert a.lipschitz == 2.0 and len(a.regions) == 2
    assert np.isnan(a.eval([5.0])["f_lo_pwa"][0])  # outside the domain
