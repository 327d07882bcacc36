"""Shared fixtures of the Python tests: where the CLI, the sources and the
built package are (set by tests/CMakeLists.txt), and a private preset library."""
import os
import pathlib
import subprocess
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))  # png_reader

SOURCE_DIR = pathlib.Path(os.environ.get("SHADELAB_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXE = os.environ.get("SHADELAB_EXE", str(SOURCE_DIR / "build/release/editor/shadelab"))
PRESETS = SOURCE_DIR / "presets"


@pytest.fixture(autouse=True)
def private_library(tmp_path, monkeypatch):
    """Each test has a user library of its own and the source tree's shipped presets."""
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "xdg"))
    monkeypatch.setenv("SHADELAB_PRESETS_DIR", str(PRESETS))
    return tmp_path / "xdg" / "shadelab" / "presets"


def run_cli(*args, check=True, env=None):
    """Runs the shadelab executable; returns the CompletedProcess."""
    result = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, env=env)
    if check and result.returncode != 0:
        raise AssertionError(f"shadelab {' '.join(map(str, args))} failed ({result.returncode}): {result.stderr}")
    return result
