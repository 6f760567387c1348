"""The scripts of examples/python run and draw their pictures (matplotlib, Agg backend), on a
small built-in data set."""

import os
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib", reason="SKIP: matplotlib not installed (Debian: python3-matplotlib)")

SMALL = ["--regions", "2", "--vehicles", "30", "--t-max", "40", "--seed", "3"]


@pytest.mark.parametrize("script, args, expect", [
    ("watch_dual_simplex.py", [], "optimal"),
    ("fig1_abstraction.py", SMALL, "soundness True"),
    ("fig2_invalidation.py", SMALL, "Model III: t_max"),
])
def test_example_draws_its_picture(source_dir, tmp_path, script, args, expect):
    out = tmp_path / (script.replace(".py", ".png"))
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp_path / "mpl"))
    proc = subprocess.run([sys.executable, str(source_dir / "examples" / "python" / script), *args, "--out", str(out)],
                          capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    assert expect in proc.stdout
    assert out.stat().st_size > 10000
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
