"""Every ```python block of docs/python.md is a complete program: each runs here, in a
temporary folder, with matplotlib drawing off screen (MPLBACKEND=Agg), so the docs stay true.
The notebook-style example writes its figure as a PNG there."""

import os
import pathlib
import re
import subprocess
import sys

import pytest

import freefloat as ff
from conftest import SOURCE

DOC = SOURCE / "docs/python.md"
BLOCKS = re.findall(r"^```python\n(.*?)^```", DOC.read_text(), flags=re.S | re.M)


def test_the_doc_has_examples():
    assert len(BLOCKS) >= 2
    assert any("savefig" in block for block in BLOCKS)


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_doc_example_runs(index, tmp_path):
    script = tmp_path / f"example_{index + 1}.py"
    script.write_text(BLOCKS[index])
    # The module this test imported, wherever PYTHONPATH found it (it may be relative).
    module = pathlib.Path(ff.__file__).resolve().parents[1]
    path = os.pathsep.join([str(module), os.environ.get("PYTHONPATH", "")])
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp_path / "mpl"), PYTHONPATH=path)
    result = subprocess.run([sys.executable, script], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert result.returncode == 0, f"docs/python.md, python block {index + 1}:\n{result.stdout}\n{result.stderr}"
    for png in re.findall(r"savefig\(\"([^\"]+\.png)\"", BLOCKS[index]):
        with open(tmp_path / png, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", png
