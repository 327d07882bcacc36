"""render() + display() give, byte for byte, the pixels of the PNG that
`shadelab render` writes for the same preset (read with png_reader, not with
Shadelab's reader), and write_image() writes that PNG, preset included."""
import json

import pytest

np = pytest.importorskip("numpy")
import shadelab  # noqa: E402

from conftest import PRESETS, run_cli  # noqa: E402
from png_reader import rgb_bytes, text_chunks  # noqa: E402

CASES = [
    ("materials/gold.json", 64, 48, []),
    ("materials/chrome.json", 40, 40, ["shading=gouraud", "specular_model=blinn-phong"]),
    ("materials/jade.json", 33, 21, ["shading=flat", "overflow=normalize", "scene.lights[0].intensity=3"]),
    ("artifacts/gouraud-missed-highlight.json", 48, 32, []),
    ("rigs/three-point.json", 32, 32, ["viewer=infinite"]),
    ("materials/gold.json", 40, 30, ["color_space=linear", "scene.lights[0].intensity=2"]),
    ("materials/jade.json", 24, 24, ["color_space=linear", "overflow=normalize"]),
]


def cli_png(tmp_path, relative, width, height, sets):
    out = tmp_path / "cli.png"
    args = ["render", PRESETS / relative, "-o", out, "--width", width, "--height", height, "--quiet"]
    for s in sets:
        args += ["--set", s]
    run_cli(*args)
    return out


def python_preset(relative, sets):
    p = shadelab.load(PRESETS / relative)
    for s in sets:
        path, value = s.split("=", 1)
        try:
            value = json.loads(value)
        except ValueError:
            pass  # a bare word, as --set takes it
        p.set(path, value)
    return p


@pytest.mark.parametrize("relative,width,height,sets", CASES)
def test_display_bytes_equal_the_cli_png(tmp_path, relative, width, height, sets):
    png_width, png_height, expected = rgb_bytes(cli_png(tmp_path, relative, width, height, sets))
    assert (png_width, png_height) == (width, height)
    p = python_preset(relative, sets)
    radiance = shadelab.render(p, width, height)
    assert radiance.dtype == np.float32 and radiance.shape == (height, width, 3)
    pixels = shadelab.display(radiance, overflow=p)
    assert pixels.dtype == np.uint8 and pixels.shape == (height, width, 3)
    assert pixels.tobytes() == expected


def test_display_is_round_255_i_without_gamma():
    radiance = np.array([[[0.0, 0.5, 1.0], [2.0, -1.0, 0.25]]], dtype=np.float32)
    assert shadelab.display(radiance).tolist() == [[[0, 128, 255], [255, 0, 64]]]
    # normalise: divided by the largest channel value, 2
    assert shadelab.display(radiance, overflow="normalize").tolist() == [[[0, 64, 128], [255, 0, 32]]]


def srgb_byte(x):
    """IEC 61966-2-1, written out here: round(255 sRGB(clamp(x)))."""
    x = min(max(float(x), 0.0), 1.0)
    e = 12.92 * x if x <= 0.0031308 else 1.055 * x ** (1 / 2.4) - 0.055
    return int(np.floor(255 * e + 0.5))


def test_display_in_the_linear_color_space_encodes_after_the_overflow_step():
    radiance = np.array([[[0.0, 0.5, 1.0], [2.0, -1.0, 0.25]]], dtype=np.float32)
    assert shadelab.display(radiance, color_space="linear").tolist() == [[[0, 188, 255], [255, 0, srgb_byte(0.25)]]]
    assert shadelab.display(radiance, overflow="normalize", color_space="linear").tolist() == [
        [[0, srgb_byte(0.25), srgb_byte(0.5)], [255, 0, srgb_byte(0.125)]]]
    # The preset says it, given as overflow or as color_space; classic stays the default.
    p = shadelab.load("gold")
    assert shadelab.display(radiance, overflow=p).tolist() == [[[0, 128, 255], [255, 0, 64]]]
    p.set("color_space", "linear")
    assert shadelab.display(radiance, overflow=p).tolist()[0][0] == [0, 188, 255]
    assert shadelab.display(radiance, color_space=p).tolist()[0][0] == [0, 188, 255]
    assert shadelab.display(radiance, overflow=p, color_space="classic").tolist()[0][0] == [0, 128, 255]
    with pytest.raises(ValueError, match="classic, linear"):
        shadelab.display(radiance, color_space="srgb")


def test_radiance_is_linear_and_unclamped():
    p = shadelab.load("gold")
    p.set("scene.lights[0].intensity", 20)
    assert float(shadelab.render(p, 32, 32).max()) > 1.0


def test_render_hands_over_its_buffer_without_a_copy():
    radiance = shadelab.render(shadelab.load("gold"), 16, 8)
    assert not radiance.flags.owndata  # the array views the renderer's image...
    assert radiance.base is not None   # ...kept alive by the capsule that owns it
    assert radiance.flags.c_contiguous and radiance.strides == (16 * 12, 12, 4)


def test_write_image_writes_the_cli_png_and_its_preset(tmp_path):
    relative, width, height, sets = CASES[2]
    _, _, expected = rgb_bytes(cli_png(tmp_path, relative, width, height, sets))
    p = python_preset(relative, sets)
    p.set("width", width)
    p.set("height", height)
    out = tmp_path / "python.png"
    shadelab.write_image(out, shadelab.render(p), preset=p)
    assert rgb_bytes(out)[2] == expected
    stored = [t for t in text_chunks(out).values() if '"shadelab"' in t]
    assert len(stored) == 1 and json.loads(stored[0]) == json.loads(p.dumps())


def test_render_size_comes_from_the_field_table():
    p = shadelab.load("gold")
    assert shadelab.render(p, 20).shape == (p.scene.render.height, 20, 3)
    top = int(shadelab.field("scene.render.width").max)
    for bad in (0, top + 1):
        with pytest.raises(ValueError, match="width"):
            shadelab.render(p, bad, 8)


def test_display_refuses_what_is_not_an_image():
    with pytest.raises(ValueError, match=r"shape \(height, width, 3\)"):
        shadelab.display(np.zeros((4, 4), dtype=np.float32))
    with pytest.raises(ValueError, match="clamp, normalize"):
        shadelab.display(np.zeros((1, 1, 3), dtype=np.float32), overflow="gamma")
