"""Shared fixtures of the Python module's tests (run by ctest: tests/CMakeLists.txt, label python).

The module comes from PYTHONPATH (the build tree's python/ folder); TGRSIM_BIN names the build's
apps/ folder, whose `tgrsim` the tests compare the module with."""

import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def tgrsim_cli():
    """Runs the build's `tgrsim` with arguments; returns the completed process (never raises)."""
    apps = os.environ.get("TGRSIM_BIN")
    if not apps:
        pytest.fail("TGRSIM_BIN (the build's apps/ folder) is not set; run the suite through ctest")
    program = pathlib.Path(apps) / "tgrsim"

    def run(*args):
        return subprocess.run([str(program), *map(str, args)], capture_output=True, text=True, check=False)

    return run
