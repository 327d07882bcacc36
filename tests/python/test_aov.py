"""render(aov=[...]) gives the terms of the illumination equation as arrays: they add up,
in float32 and in docs/model.md's order, to the combined image exactly, and they are the
channels of the EXR `shadelab render --aov` writes (read with OpenImageIO's own Python
bindings, by channel name, not through Shadelab)."""
import pytest

np = pytest.importorskip("numpy")
oiio = pytest.importorskip("OpenImageIO")
import shadelab  # noqa: E402

from conftest import PRESETS, run_cli  # noqa: E402

TERMS = ["ambient", "diffuse", "specular", "emission", "n_dot_l0", "normal"]


def preset():
    p = shadelab.load(PRESETS / "rigs/opengl-spot-light.json")
    p.set("material.emission", [0.2, 0.4, 0.6])
    p.set("material.shininess", 12)
    return p


def test_terms_add_up_to_the_combined_exactly():
    out = shadelab.render(preset(), 40, 32, aov=TERMS)
    assert list(out) == ["combined", *TERMS, "covered"]
    assert out["combined"].shape == (32, 40, 3) and out["combined"].dtype == np.float32
    assert out["n_dot_l0"].shape == (32, 40)
    assert out["normal"].shape == (32, 40, 3)
    covered = out["covered"].astype(bool)
    assert 300 < covered.sum() < covered.size
    total = ((out["emission"] + out["ambient"]) + out["diffuse"]) + out["specular"]
    assert np.array_equal(total[covered], out["combined"][covered])
    assert (out["diffuse"][covered] > 0).any() and (out["specular"][covered] > 0).any()
    for name in TERMS:
        assert not out[name][~covered].any(), name
    # The combined agrees with a plain render (not bit for bit: a scalar evaluation).
    plain = shadelab.render(preset(), 40, 32)
    assert np.allclose(out["combined"], plain, rtol=1e-5, atol=1e-6)


def test_arrays_share_the_render_and_are_writable_views():
    out = shadelab.render(preset(), 16, 16, aov=["diffuse"])
    assert not out["diffuse"].flags.owndata and not out["combined"].flags.owndata
    assert out["diffuse"].base is not None


def test_the_terms_are_the_cli_exr_channels(tmp_path):
    p = preset()
    p.set("scene.render.width", 40)
    p.set("scene.render.height", 32)
    source = tmp_path / "p.json"
    p.save(source)
    exr = tmp_path / "terms.exr"
    run_cli("render", source, "-o", exr, "--aov", ",".join(TERMS), "--quiet")
    image = oiio.ImageInput.open(str(exr))
    names = list(image.spec().channelnames)
    pixels = image.read_image("float")
    image.close()
    assert sorted(names) == sorted(["R", "G", "B", *(f"{t}.{c}" for t in ["ambient", "diffuse", "specular", "emission"] for c in "RGB"),
                                    "n_dot_l0.Y", "normal.X", "normal.Y", "normal.Z"])

    def channels(*wanted):
        return np.stack([pixels[:, :, names.index(w)] for w in wanted], axis=-1)

    out = shadelab.render(p, aov=TERMS)
    assert np.array_equal(channels("R", "G", "B"), out["combined"])
    for t in ["ambient", "diffuse", "specular", "emission"]:
        assert np.array_equal(channels(f"{t}.R", f"{t}.G", f"{t}.B"), out[t]), t
    assert np.array_equal(pixels[:, :, names.index("n_dot_l0.Y")], out["n_dot_l0"])
    assert np.array_equal(channels("normal.X", "normal.Y", "normal.Z"), out["normal"])


def test_bad_names_are_value_errors():
    with pytest.raises(ValueError, match="no term named 'difuse'"):
        shadelab.render(preset(), 8, 8, aov=["difuse"])
    with pytest.raises(ValueError, match="n_dot_l3"):
        shadelab.render(preset(), 8, 8, aov=["n_dot_l3"])
