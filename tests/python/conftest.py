"""Shared pieces of the pytest tests of the discern Python module (tests/python).

ctest runs each test file with PYTHONPATH pointing at build/python and these variables set:
  DISCERN_SOURCE_DIR  the source tree (default: two folders up from here)
  DISCERN_DATA_DIR    the shared test data, netlib/ miplib3/ sos/ (default: ../shared/data)
  DISCERN_EXE         the discern program, for the comparisons with the command line
By hand:  PYTHONPATH=build/python DISCERN_EXE=build/apps/discern python3 -m pytest tests/python
Tests whose data or program is missing are skipped with the reason.
"""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("DISCERN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA_DIR = pathlib.Path(os.environ.get("DISCERN_DATA_DIR", SOURCE_DIR.parent / "shared" / "data"))


def data_set(name):
    """The folder of a shared test set; the test is skipped when it is missing."""
    folder = DATA_DIR / name
    if not (folder / "OPTIMA.txt").exists():
        pytest.skip(f"SKIP: {folder} not found (set DISCERN_DATA_DIR to the folder holding {name}/)")
    return folder


def netlib_optima():
    """netlib/OPTIMA.txt: name -> exact optimum (without the objective constant; only e226 has one)."""
    optima = {}
    for line in (data_set("netlib") / "OPTIMA.txt").read_text().splitlines():
        fields = line.split()
        if not fields or fields[0].startswith("#") or fields[1] == "NA":
            continue
        optima[fields[0]] = float(fields[1])
    return optima


class Cli:
    """Runs the discern program."""

    def __init__(self, exe):
        self.exe = exe

    def run(self, *args, check=True):
        proc = subprocess.run([self.exe, *map(str, args)], capture_output=True, text=True)
        if check and proc.returncode != 0:
            raise AssertionError(f"discern {' '.join(map(str, args))} exited {proc.returncode}:\n{proc.stderr}")
        return proc

    def json(self, *args):
        return json.loads(self.run(*args, "--json").stdout)


@pytest.fixture(scope="module")
def cli():
    exe = os.environ.get("DISCERN_EXE", str(SOURCE_DIR / "build" / "apps" / "discern"))
    if not os.access(exe, os.X_OK):
        pytest.skip(f"SKIP: the discern program {exe} not found (set DISCERN_EXE)")
    return Cli(exe)


@pytest.fixture(scope="module")
def source_dir():
    return SOURCE_DIR
