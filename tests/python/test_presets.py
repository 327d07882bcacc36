"""Presets from Python: load, loads, dumps and save round trips in the CLI's
canonical format, --set's grammar, attribute access, lights as a list, and
exceptions that name the file and the field and leave the preset unchanged."""
import copy
import json
import pickle

import pytest

import shadelab
from conftest import PRESETS, run_cli


@pytest.mark.parametrize("name", ["gold", "three-point", "gouraud-missed-highlight"])
def test_dumps_is_the_canonical_text_the_cli_writes(name):
    p = shadelab.load(name)
    assert p.dumps() == run_cli("preset", "show", name).stdout
    assert shadelab.loads(p.dumps()).dumps() == p.dumps()


def test_a_saved_edit_is_what_the_cli_formats(tmp_path):
    p = shadelab.load("gold")
    p.set("scene.lights[0].position", [1, 2, 3])
    out = tmp_path / "edited.json"
    p.save(out)
    messy = tmp_path / "messy.json"
    messy.write_text(json.dumps(json.loads(p.dumps()), indent=7))
    run_cli("preset", "format", messy)
    assert messy.read_text() == out.read_text()


def test_save_then_load_gives_the_same_preset_and_bytes(tmp_path):
    p = shadelab.load("three-point")
    p.material.kd = (0.1, 0.2, 0.3)
    out = tmp_path / "sub" / ".." / "copy.json"
    (tmp_path / "sub").mkdir()
    p.save(out)
    assert out.read_text() == p.dumps()
    q = shadelab.load(out)
    assert q == p and q.dumps() == p.dumps()
    assert not list(tmp_path.glob("*.tmp*"))  # atomic: no temporary file left behind


def test_save_keeps_a_backup_when_asked(tmp_path):
    out = tmp_path / "a.json"
    out.write_text("old")
    shadelab.load("gold").save(out, keep_backup=True)
    assert (tmp_path / "a.json.bak").read_text() == "old"


def test_set_speaks_the_grammar_of_dash_dash_set():
    p = shadelab.load("gold")
    p.set("scene.lights[0].position", [1, 2, 3])
    p.set("shininess", 12)          # an alias, as --set shininess=12
    p.set("shading", "gouraud")
    assert p.scene.lights[0].position == (1.0, 2.0, 3.0)
    assert p.material.shininess == 12.0
    assert p.get("scene.render.shading") == "gouraud"
    assert json.loads(p.dumps())["scene"]["lights"][0]["position"] == [1, 2, 3]


def test_attributes_read_and_write_fields():
    p = shadelab.load("gold")
    p.material.kd = (0.8, 0.2, 0.1)
    assert p.material.kd == (0.8, 0.2, 0.1)
    p.scene.camera.fov_y = 50
    assert json.loads(p.dumps())["scene"]["camera"]["fov_y"] == 50
    p.name = "Red gold"
    assert p.name == "Red gold"
    assert "kd" in dir(p.material)


def test_a_bad_value_raises_value_error_naming_the_field_and_changes_nothing():
    p = shadelab.load(PRESETS / "materials" / "gold.json")
    before = p.dumps()
    with pytest.raises(ValueError, match=r"gold\.json.*material\.kd\[0\].*got 2"):
        p.material.kd = (2, 0, 0)
    with pytest.raises(ValueError, match=r"material\.shininess"):
        p.set("shininess", 0)
    with pytest.raises(ValueError, match=r"scene\.render\.shading"):
        p.scene.render.shading = "raytraced"
    with pytest.raises(ValueError, match=r"no light 7"):
        p.set("scene.lights[7].intensity", 1)
    with pytest.raises(ValueError):
        p.set("scene.nonsense", 1)
    with pytest.raises(ValueError):
        p.material.kd = (float("nan"), 0, 0)
    with pytest.raises(ValueError):
        p.material.kd = object()
    assert p.dumps() == before


def test_unknown_attributes_are_attribute_errors():
    p = shadelab.load("gold")
    with pytest.raises(AttributeError, match="kd"):
        p.material.kdd
    with pytest.raises(AttributeError):
        p.material.kdd = (0, 0, 0)


def test_lights_are_a_list_to_append_to_and_delete_from():
    p = shadelab.load("three-point")
    n = len(p.scene.lights)
    p.scene.lights.append(type="directional", direction=[0, -1, 0], intensity=0.5)
    assert len(p.scene.lights) == n + 1
    last = p.scene.lights[-1]
    assert (last.type, last.direction, last.intensity) == ("directional", (0.0, -1.0, 0.0), 0.5)
    assert last.diffuse == tuple(shadelab.field("scene.lights[].diffuse").default)  # the table's default
    first = p.scene.lights[0].position
    del p.scene.lights[0]
    assert len(p.scene.lights) == n and p.scene.lights[0].position != first or n == 1
    with pytest.raises(IndexError):
        p.scene.lights[99]
    with pytest.raises(ValueError, match="type"):
        p.scene.lights.append(type="area")
    assert len(p.scene.lights) == n
    p.scene.lights.clear()
    assert len(p.scene.lights) == 0


def test_lights_are_limited_by_the_field_table():
    p = shadelab.load("gold")
    p.scene.lights.clear()
    most = int(shadelab.field("scene.lights").max)
    for _ in range(most):
        p.scene.lights.append()
    with pytest.raises(ValueError, match="scene.lights"):
        p.scene.lights.append()
    assert len(p.scene.lights) == most


def test_validate_gives_the_cli_messages():
    p = shadelab.load("gold")
    assert p.validate() == []


def test_loads_and_load_errors(tmp_path):
    with pytest.raises(ValueError, match=r"broken\.json: .*invalid JSON"):
        shadelab.loads("{", source="broken.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"shadelab": 1, "material": {"kd": [0.5, 2, 0]}}')
    with pytest.raises(ValueError, match=r"bad\.json: material\.kd\[1\]"):
        shadelab.load(bad)
    with pytest.raises(FileNotFoundError):
        shadelab.load(tmp_path / "missing.json")
    with pytest.raises(OSError):
        shadelab.load("no-such-preset-in-any-library")
    with pytest.raises(OSError):
        shadelab.load("gold").save(tmp_path / "no" / "folder" / "x.json")


def test_unknown_fields_are_warnings_and_kept():
    with pytest.warns(UserWarning, match="tonemap"):
        p = shadelab.loads('{"shadelab": 1, "scene": {"render": {"tonemap": "aces"}}}')
    assert json.loads(p.dumps())["scene"]["render"]["tonemap"] == "aces"


def test_presets_pickle_and_copy():
    p = shadelab.load("jade")
    p.material.ks = (0.1, 0.1, 0.1)
    for q in (pickle.loads(pickle.dumps(p)), copy.copy(p), copy.deepcopy(p), p.copy()):
        assert q == p and q is not p
    q = p.copy()
    q.material.shininess = 3
    assert p.material.shininess != 3


def test_library_lists_finds_and_saves(private_library):
    lib = shadelab.library()
    names = {e.name for e in lib.list()}
    assert {"gold", "three-point"} <= names and "gold" in lib
    p = lib.load("gold")
    p.material.kd = (0.2, 0.2, 0.2)
    path = lib.save("grey-gold", p)
    assert path.parent == private_library and path.read_text() == p.dumps()
    entry = lib.find("grey-gold")
    assert entry.category == "user" and entry.origin == "user" and entry.has_material
    assert shadelab.load("grey-gold") == p
    with pytest.raises(ValueError):
        lib.save_as("grey-gold", p)  # exists
    with pytest.raises(ValueError):
        lib.save("../escape", p)


def test_validate_file_gives_every_problem_as_the_cli_does(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"shadelab": 1, "material": {"kd": [0.5, 2, 0], "shininess": -1},'
                   ' "scene": {"render": {"shading": "raytraced"}}}')
    cli = run_cli("preset", "validate", bad, check=False)
    assert cli.returncode != 0
    prefix = "shadelab preset: "  # every CLI error names its subcommand first
    expected = [line.removeprefix(prefix) for line in cli.stderr.splitlines() if line.startswith(prefix + str(bad))]
    assert len(expected) == 3
    assert shadelab.validate_file(bad) == expected
