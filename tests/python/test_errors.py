"""Bad input raises discern.InputError (a ValueError) with the message of the command line,
naming the file, the line and the field; a bad keyword raises TypeError naming it."""

import re

import numpy as np
import pytest

import discern


def cli_message(proc, prefix):
    """The message of `discern` on stderr after its prefix ("discern solve: error: ")."""
    line = proc.stderr.strip().splitlines()[0]
    assert line.startswith(prefix), line
    return line[len(prefix):]


def malformed_files(source_dir):
    folder = source_dir / "tests" / "cli" / "malformed"
    return sorted(folder.glob("*.mps")) + sorted(folder.glob("*.lp"))


def test_malformed_models_raise_the_cli_message(cli, source_dir):
    files = malformed_files(source_dir)
    assert len(files) >= 10
    for path in files:
        expected = re.search(r"expect-error: (.*)", path.read_text(errors="replace")).group(1).strip()
        with pytest.raises(discern.InputError) as error:
            discern.read_model(path)
        message = str(error.value)
        assert re.search(expected, message), (path.name, message)
        assert message == cli_message(cli.run("solve", path, check=False), "discern solve: error: ")
        assert error.value.file == str(path) and error.value.line > 0
        assert isinstance(error.value, ValueError)
        # solve() reads the file the same way
        with pytest.raises(discern.InputError, match=re.escape(message)):
            discern.solve(path)


def test_missing_files(cli, tmp_path):
    missing = tmp_path / "no_such_file.mps"
    with pytest.raises(discern.InputError) as error:
        discern.read_model(missing)
    assert str(error.value) == cli_message(cli.run("solve", missing, check=False), "discern solve: error: ")
    assert error.value.file == str(missing)
    for call in (discern.load_abstraction, discern.load_inclusion_models):
        with pytest.raises(discern.InputError, match="no_such_file.mps: cannot open file"):
            call(missing)


@pytest.mark.parametrize("name, field", [("missing_field", "models[0].regions[1].A_lo"),
                                         ("bad_row", r"models[1].regions[0].S[0]"), ("bad_noise", "models[0].W"),
                                         ("syntax_error", None)])
def test_malformed_inclusion_models(cli, source_dir, name, field):
    path = source_dir / "tests" / "cli" / "discrimination" / f"{name}.json"
    with pytest.raises(discern.InputError) as error:
        discern.load_inclusion_models(path)
    assert str(error.value) == cli_message(cli.run("detect", path, check=False), "discern: error: ")
    if field:
        assert error.value.field == field
    else:
        assert error.value.line == 4


def test_malformed_abstraction_file(tmp_path):
    x = np.linspace(0, 1, 20)
    discern.abstract(x, x, pieces=2).save(tmp_path / "good.json")
    text = (tmp_path / "good.json").read_text().replace('"lipschitz"', '"lipschitz_"', 1)
    (tmp_path / "bad.json").write_text(text)
    with pytest.raises(discern.InputError) as error:
        discern.load_abstraction(tmp_path / "bad.json")
    assert error.value.field == "lipschitz" and "bad.json" in str(error.value)


def test_bad_arrays_name_the_argument():
    c = np.ones(3)
    A = np.ones((2, 3))
    with pytest.raises(discern.InputError, match="field 'A'.*2 columns"):
        discern.Model.from_arrays(c, np.ones((2, 2)))
    with pytest.raises(discern.InputError, match="field 'row_lower'.*expected 2 entries"):
        discern.Model.from_arrays(c, A, row_lower=[1, 2, 3])
    with pytest.raises(discern.InputError, match="bound is NaN|NaN"):
        discern.Model.from_arrays(c, A, col_lower=[0, np.nan, 0])
    with pytest.raises(discern.InputError, match="field 'sense'"):
        discern.Model.from_arrays(c, A, sense="up")
    with pytest.raises(discern.InputError, match="sos1\\[0\\].*unknown column 7"):
        discern.Model.from_arrays(c, A, sos1=[[0, 7]])
    with pytest.raises(discern.InputError, match="A\\[1, 2\\].*not finite"):
        discern.Model.from_arrays(c, np.array([[1, 0, 0], [0, 0, np.inf]]))
    with pytest.raises(discern.InputError, match="field 'c'"):
        discern.Model.from_arrays([["a"]], A)


def test_bad_inclusion_model_arrays():
    one = np.eye(1)
    region = dict(S=[[1.0], [-1.0]], beta=[1.0, 0.0], A_lo=one, h_lo=[0.0], A_up=np.eye(2), h_up=[0.0])
    with pytest.raises(discern.InputError, match="regions\\[0\\].A_up"):
        discern.InclusionModel("m", one, ([-1], [1]), ([-1], [1]), [region])
    with pytest.raises(discern.InputError, match="regions\\[0\\].A_lo.*missing field"):
        discern.InclusionModel("m", one, ([-1], [1]), ([-1], [1]), [dict(S=[[1.0]], beta=[1.0])])


def test_bad_options():
    model = discern.Model.from_arrays([1.0], None, col_lower=[0.0], col_upper=[1.0])
    with pytest.raises(TypeError, match="'frobnicate'"):
        discern.solve(model, frobnicate=True)
    with pytest.raises(TypeError, match="'presolv'"):
        discern.LpSolver(model, presolv=False)
    with pytest.raises(discern.InputError, match="field 'pricing'"):
        discern.solve(model, pricing="fastest")
    with pytest.raises(discern.InputError, match="field 'time_limit'"):
        discern.solve(model, time_limit=-1)
    with pytest.raises(discern.InputError, match="field 'time_limit'"):
        discern.solve(model, time_limit=float("nan"))
    with pytest.raises(discern.InputError, match="field 'log_level'"):
        discern.solve(model, log_level="loud")
    with pytest.raises(discern.InputError, match="field 'presolve'"):
        discern.solve(model, presolve="no")
    assert discern.solve(model, time_limit=float("inf")).status == "optimal"
    with pytest.raises(discern.InputError, match="field 'pair'"):
        discern.detect([], pair=(0, 1))
