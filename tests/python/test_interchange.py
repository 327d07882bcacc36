"""export_gltf, export_mtl and import_file against what the CLI writes and
reads for the same files."""
import json

import pytest

import shadelab
from conftest import PRESETS, run_cli

GOLD = PRESETS / "materials" / "gold.json"


def test_export_mtl_is_the_text_of_export_mtl():
    p = shadelab.load(str(GOLD))
    assert shadelab.export_mtl(p) == run_cli("export-mtl", GOLD, "-o", "-").stdout


def test_export_mtl_writes_a_file(tmp_path):
    out = tmp_path / "gold.mtl"
    shadelab.export_mtl(shadelab.load(str(GOLD)), out)
    assert out.read_text() == run_cli("export-mtl", GOLD, "-o", "-").stdout
    with pytest.raises(ValueError, match="no material"):
        shadelab.export_mtl(shadelab.load("three-point"))


@pytest.mark.parametrize("ext", [".gltf", ".glb"])
def test_export_gltf_writes_the_bytes_of_shadelab_export(tmp_path, ext):
    mine, cli = tmp_path / ("mine" + ext), tmp_path / ("cli" + ext)
    p = shadelab.load(GOLD)
    shadelab.export_gltf(p, mine, mesh="torus", lights=True)
    run_cli("export", GOLD, "-o", cli, "--mesh", "torus", "--lights")
    assert mine.read_bytes() == cli.read_bytes()


def test_export_gltf_without_a_mesh_and_bad_names(tmp_path):
    mine, cli = tmp_path / "m.gltf", tmp_path / "c.gltf"
    shadelab.export_gltf(shadelab.load(GOLD), mine, mesh=None)
    run_cli("export", GOLD, "-o", cli, "--no-mesh")
    assert mine.read_bytes() == cli.read_bytes()
    with pytest.raises(ValueError, match=r"\.gltf or \.glb"):
        shadelab.export_gltf(shadelab.load(GOLD), tmp_path / "x.obj")
    with pytest.raises(OSError):
        shadelab.export_gltf(shadelab.load(GOLD), tmp_path / "missing" / "x.glb")


def test_import_gltf_gives_what_shadelab_import_gives(tmp_path):
    glb, out = tmp_path / "gold.glb", tmp_path / "gold.json"
    run_cli("export", GOLD, "-o", glb)
    run_cli("import", glb, "-o", out)
    (imported,) = shadelab.import_file(glb)
    assert imported.dumps() == out.read_text()


def test_import_mtl_gives_what_shadelab_import_gives(tmp_path):
    mtl = tmp_path / "two.mtl"
    mtl.write_text("newmtl first\nKa 0.1 0.1 0.1\nKd 0.5 0.2 0.1\nKs 0.3 0.3 0.3\nNs 20\nillum 2\n"
                   "newmtl second\nKd 0.9 0.9 0.9\nKs 0 0 0\nNs 1\nillum 1\n")
    folder = tmp_path / "lib"
    folder.mkdir()
    run_cli("import", mtl, "-o", folder)
    presets = shadelab.import_file(mtl)
    assert [p.name for p in presets] == ["first", "second"]
    for p in presets:
        assert p.dumps() == (folder / (p.name + ".json")).read_text()


def test_import_image_gives_the_preset_it_carries(tmp_path):
    png = tmp_path / "jade.png"
    run_cli("render", PRESETS / "materials" / "jade.json", "-o", png, "--size", 16, "--quiet")
    (p,) = shadelab.import_file(png)
    assert p.dumps() == run_cli("import", png).stdout


def test_import_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        shadelab.import_file(tmp_path / "none.mtl")
    txt = tmp_path / "notes.txt"
    txt.write_text("x")
    with pytest.raises(ValueError, match=r"notes\.txt: cannot import"):
        shadelab.import_file(txt)
    empty = tmp_path / "empty.mtl"
    empty.write_text("# nothing\n")
    with pytest.raises(ValueError, match=r"empty\.mtl"):
        shadelab.import_file(empty)
    broken = tmp_path / "broken.glb"
    broken.write_bytes(b"glTF\x02\x00\x00\x00junk")
    with pytest.raises(ValueError, match=r"broken\.glb"):
        shadelab.import_file(broken)
    plain = tmp_path / "plain.png"
    import numpy as np
    shadelab.write_image(plain, np.zeros((2, 2, 3), dtype=np.float32))
    with pytest.raises(ValueError, match="carries no Shadelab preset"):
        shadelab.import_file(plain)
    assert json.loads(shadelab.load(GOLD).dumps())["shadelab"] == 1
