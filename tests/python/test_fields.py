"""The field table as the module exposes it agrees with docs/preset.schema.json
(parsed here with json, independently of the code), and every setter accepts
exactly the table's range: the bound itself (unless exclusive), not beyond."""
import json
import math

import pytest

import shadelab
from conftest import SOURCE_DIR

SCHEMA = json.loads((SOURCE_DIR / "docs" / "preset.schema.json").read_text())


def resolve(node):
    """The node with its $ref followed (the referring node's own keys win)."""
    while "$ref" in node:
        target = SCHEMA
        for part in node["$ref"].lstrip("#/").split("/"):
            target = target[part]
        merged = dict(target)
        merged.update({k: v for k, v in node.items() if k != "$ref"})
        node = merged
    return node


def schema_of(path):
    node = SCHEMA
    for part in path.split("."):
        node = resolve(node)
        if part.endswith("[]"):
            node = resolve(node["properties"][part[:-2]])["items"]
        else:
            node = node["properties"][part]
    return resolve(node)


def number_schema(field):
    node = schema_of(field.path)
    if "anyOf" in node:  # a range plus extra constants (spot_cutoff's 180): the range's branch
        ranges = [branch for branch in node["anyOf"] if "const" not in branch]
        assert len(ranges) == 1
        node = {**{k: v for k, v in node.items() if k != "anyOf"}, **ranges[0]}
    if field.type in ("rgb", "vec3"):
        node = resolve(node)
        assert all(resolve(item) == resolve(node["prefixItems"][0]) for item in node["prefixItems"])
        node = resolve(node["prefixItems"][0])
    return node


FIELDS = shadelab.fields()


def test_the_table_has_every_field_of_the_schema():
    paths = {f.path for f in FIELDS}
    assert {"material.kd", "material.shininess", "scene.lights[].position", "scene.render.width"} <= paths
    for f in FIELDS:
        schema_of(f.path)  # a KeyError names a field the schema lacks


@pytest.mark.parametrize("field", [f for f in FIELDS if f.type in ("number", "integer", "rgb", "vec3")],
                         ids=lambda f: f.path)
def test_numeric_ranges_agree_with_the_schema(field):
    node = number_schema(field)
    assert node["type"] == ("integer" if field.type == "integer" else "number")
    if field.min_exclusive:
        assert node.get("exclusiveMinimum") == field.min and "minimum" not in node
    else:
        assert node.get("minimum") == field.min
    assert node.get("maximum") == field.max
    if field.nonzero:
        assert schema_of(field.path)["not"] == {"const": [0, 0, 0]}


@pytest.mark.parametrize("field", [f for f in FIELDS if f.type == "enumeration"], ids=lambda f: f.path)
def test_choices_agree_with_the_schema(field):
    assert schema_of(field.path)["enum"] == field.choices


def test_the_list_limit_agrees_with_the_schema():
    lights = shadelab.field("scene.lights")
    assert schema_of("scene.lights")["maxItems"] == lights.max


def concrete(path):
    return path.replace("[]", "[0]")


def value_for(field, x):
    if field.type == "integer":
        return int(x)
    if field.type in ("rgb", "vec3"):
        return [x, field.default[1], field.default[2]]  # the first channel at x, the others as they are
    return x


def preset_for(field):
    p = shadelab.load("three-point")
    p.set("material.kd", [0.5, 0.5, 0.5])
    if field.path.startswith("scene.mesh."):
        p.set("scene.mesh.shape", "cube")  # no shape minimum: the table's own bounds apply
    if field.path.startswith("scene.lights[].spot_"):
        p.set("scene.lights[0].type", "spot")  # only a spot light keeps its cone
    return p


def beyond(x, direction):
    return x + direction * max(1.0, abs(x)) * 1e-3 if not math.isinf(x) else None


@pytest.mark.parametrize("field", [f for f in FIELDS if f.type in ("number", "integer", "rgb", "vec3")],
                         ids=lambda f: f.path)
def test_every_setter_takes_the_range_of_the_table(field):
    path = concrete(field.path)
    lowest = -math.inf if field.min is None else field.min
    highest = math.inf if field.max is None else field.max
    inside = [x for x in (field.max,) if x is not None]
    if field.min is not None and not field.min_exclusive:
        inside.append(field.min)
    if field.min is not None and field.min_exclusive:
        inside.append(field.min + (1 if field.type == "integer" else 1e-6))
    step = 1 if field.type == "integer" else None
    outside = []
    if field.min is not None:
        outside.append(field.min if field.min_exclusive else (field.min - step if step else beyond(field.min, -1)))
    if field.max is not None:
        outside.append(field.max + step if step else beyond(field.max, 1))
    for x in inside:
        p = preset_for(field)
        p.set(path, value_for(field, x))
        got = p.get(path)
        assert (got[0] if isinstance(got, tuple) else got) == pytest.approx(x)
    for x in outside:
        p = preset_for(field)
        before = p.dumps()
        channel = "[0]" if field.type in ("rgb", "vec3") else ""
        with pytest.raises(ValueError) as raised:
            p.set(path, value_for(field, x))
        assert concrete(field.path) + channel in str(raised.value)
        assert field.range_text in str(raised.value)
        assert p.dumps() == before
    assert lowest <= highest


def test_attribute_setters_refuse_as_the_table_says():
    p = shadelab.load("gold")
    kd = shadelab.field("kd")
    with pytest.raises(ValueError, match=r"material\.kd\[0\]: .*" + ".*got 2"):
        p.material.kd = (2, 0, 0)
    assert kd.range_text in str(pytest.raises(ValueError, setattr, p.material, "kd", (0, 0, 9)).value)
    with pytest.raises(ValueError, match="not"):
        p.scene.camera.up = (0, 0, 0)  # nonzero
