"""What the Python tests share: the source tree and the `freefloat` binary they compare with."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]


def cli_path():
    # CTest passes the binary it built; by hand, the release preset's.
    path = os.environ.get("FREEFLOAT_CLI") or str(SOURCE / "build/release/apps/freefloat")
    if not os.access(path, os.X_OK):
        pytest.fail(f"no freefloat binary at {path}: build it, or set FREEFLOAT_CLI")
    return path


def run_cli(*args, check=True):
    """`freefloat ARGS...` from the source tree; the CompletedProcess, text."""
    result = subprocess.run([cli_path(), *map(str, args)], cwd=SOURCE, capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"freefloat {' '.join(map(str, args))}: exit {result.returncode}\n{result.stderr}")
    return result
