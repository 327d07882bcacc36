"""examples/sweep_dask.py on a LocalCluster of 2 workers: 48 images, each
carrying its preset, a manifest that matches them, a failure retried, and a
failure that stays reported rather than lost."""
import csv
import json
import os
import subprocess
import sys

import pytest

pytest.importorskip("numpy")
pytest.importorskip("distributed")

from conftest import SOURCE_DIR  # noqa: E402
from png_reader import read_png, text_chunks  # noqa: E402

SCRIPT = SOURCE_DIR / "examples" / "sweep_dask.py"


def sweep(out, *extra):
    return subprocess.run([sys.executable, str(SCRIPT), "--count", "48", "--size", "24", "--out", str(out),
                           "--workers", "2", *map(str, extra)], capture_output=True, text=True, timeout=300)


def stored_preset(path):
    (text,) = [t for t in text_chunks(path).values() if '"shadelab"' in t]
    return json.loads(text)


def test_48_images_with_their_presets_and_a_manifest(tmp_path):
    result = sweep(tmp_path, "--inject-failure", 5)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / ".injected-failure").exists()  # image 5 failed once, and was retried
    assert "48/48 images" in result.stderr
    with open(tmp_path / "manifest.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 48 and {r["status"] for r in rows} == {"ok"}
    assert sorted(p.name for p in tmp_path.glob("*.png")) == sorted(r["file"] for r in rows)
    hues = set()
    for row in rows:
        width, height, _, _ = read_png(tmp_path / row["file"])
        assert (width, height) == (24, 24)
        material = stored_preset(tmp_path / row["file"])["material"]
        assert material["kd"] == pytest.approx([float(row[k]) for k in ("kd_r", "kd_g", "kd_b")])
        assert material["ks"] == pytest.approx([float(row[k]) for k in ("ks_r", "ks_g", "ks_b")])
        assert material["shininess"] == pytest.approx(float(row["shininess"]))
        hues.add(row["hue"])
    assert len(hues) > 1


def test_a_task_that_keeps_failing_is_reported_not_lost(tmp_path):
    result = sweep(tmp_path, "--inject-failure", 3, "--retries", 0)
    assert result.returncode == 1
    assert "image 3 failed" in result.stderr
    with open(tmp_path / "manifest.csv", newline="") as f:
        rows = {int(r["index"]): r for r in csv.DictReader(f)}
    assert rows[3]["status"] == "failed" and "injected failure" in rows[3]["error"]
    assert sum(r["status"] == "ok" for r in rows.values()) == 47
    assert not (tmp_path / "0003.png").exists()
