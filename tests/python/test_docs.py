"""The Python examples of docs/python.md run as written (in a folder of their own)."""
import re

import pytest

pytest.importorskip("numpy")

from conftest import SOURCE_DIR  # noqa: E402

BLOCKS = re.findall(r"```python\n(.*?)```", (SOURCE_DIR / "docs" / "python.md").read_text(), re.S)


def test_the_document_has_examples():
    assert BLOCKS


@pytest.mark.parametrize("block", BLOCKS, ids=lambda b: b.splitlines()[0][:40])
def test_example_runs(block, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    exec(compile(block, "docs/python.md", "exec"), {})
