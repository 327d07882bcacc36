# How Shadelab's glTF exports look in Blender (docs/gltf.md, "Measured in Blender").
# Runs inside Blender:
#   blender -b --factory-startup --python-exit-code 1 -P tools/look/look.py -- \
#       --shadelab build/release/editor/shadelab --out build/look [--size 160] [--samples 16]
#       [--materials gold,jade,...] [--mappings shadelab,present,obj2gltf,assimp]
# For each classic material: a preset with one point light and no ambient, exported with
# --lights, imported with Blender's glTF importer in its default lighting mode, lights
# made punctual (radius 0), rendered with Cycles (black world, Standard view transform),
# and compared over the sphere with Shadelab's float render encoded as linear light to
# sRGB (its "linear" preview): CIE76 Delta E, mean and 95th percentile.
# Exit code: 0, or 1 when --goal is given and a material misses it, or 2 on bad input.
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

np.bool = bool  # Blender 3.4's glTF importer uses np.bool, which numpy 1.24 removed
import bpy  # noqa: E402

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="look.py")
    p.add_argument("--shadelab", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--size", type=int, default=160)
    p.add_argument("--samples", type=int, default=16)
    p.add_argument("--materials", default="")
    p.add_argument("--mappings", default="shadelab")
    p.add_argument("--falloff", choices=["inverse-square", "constant"], default="inverse-square",
                   help="the point light's attenuation: c3 = 1 (glTF's own falloff) or the default c1 = 1")
    p.add_argument("--goal", action="store_true", help="exit 1 unless every mean <= 6 and p95 <= 15")
    return p.parse_args(argv)


# --- the mappings of other tools, applied to the exported file's factors --------------

def luminance(c):
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]


def present_mapping(material, factors):
    """Shadelab's mapping before the fitted specular: F0 = ks, the same roughness."""
    factors["specularColorFactor"] = [k / 0.04 for k in material["ks"]]


def obj2gltf_mapping(material, factors):
    """CesiumGS obj2gltf: roughness = 1 - Ns/1000 (times 1 - lum(Ks) when lum(Ks) < 0.1), F0 0.04."""
    ns = material["shininess"]
    r = min(max(1.0 - ns / 1000.0, 0.0), 1.0)
    if luminance(material["ks"]) < 0.1:
        r *= 1.0 - luminance(material["ks"])
    factors["roughness"] = r
    factors["specularColorFactor"] = None


def assimp_mapping(material, factors):
    """Assimp's glTF 2 exporter: roughness = 1 - sqrt(Ns/1000) lum(Ks), F0 0.04."""
    ns = min(material["shininess"], 1000.0)
    factors["roughness"] = min(max(1.0 - math.sqrt(ns / 1000.0) * luminance(material["ks"]), 0.0), 1.0)
    factors["specularColorFactor"] = None


MAPPINGS = {"shadelab": None, "present": present_mapping, "obj2gltf": obj2gltf_mapping, "assimp": assimp_mapping}


def remap(gltf_path, material, mapping):
    if MAPPINGS[mapping] is None:
        return
    with open(gltf_path) as f:
        gltf = json.load(f)
    m = gltf["materials"][0]
    factors = {"roughness": m["pbrMetallicRoughness"]["roughnessFactor"], "specularColorFactor": "keep"}
    MAPPINGS[mapping](material, factors)
    m["pbrMetallicRoughness"]["roughnessFactor"] = factors["roughness"]
    if factors["specularColorFactor"] is None:
        m["extensions"].pop("KHR_materials_specular", None)
        gltf["extensionsUsed"].remove("KHR_materials_specular")
    elif factors["specularColorFactor"] != "keep":
        m["extensions"]["KHR_materials_specular"]["specularColorFactor"] = factors["specularColorFactor"]
    m.pop("extras", None)  # the factors are now another tool's
    with open(gltf_path, "w") as f:
        json.dump(gltf, f)


# --- colour ---------------------------------------------------------------------------

def lab(linear):
    """CIE L*a*b* (D65) of linear sRGB clamped to [0, 1], i.e. of the 8-bit display value."""
    c = np.clip(linear, 0.0, 1.0)
    m = np.array([[0.4124564, 0.3575761, 0.1804375],
                  [0.2126729, 0.7151522, 0.0721750],
                  [0.0193339, 0.1191920, 0.9503041]])
    xyz = c @ m.T / np.array([0.95047, 1.0, 1.08883])
    e = 216 / 24389
    f = np.where(xyz > e, np.cbrt(xyz), (24389 / 27 * xyz + 16) / 116)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])], -1)


def load_pixels(path, size):
    image = bpy.data.images.load(path)
    image.colorspace_settings.name = "Linear"  # EXR: already linear; no transform
    px = np.array(image.pixels[:], dtype=np.float64).reshape(image.size[1], image.size[0], image.channels)
    bpy.data.images.remove(image)
    if px.shape[0] != size or px.shape[1] != size:
        raise SystemExit(f"look.py: {path}: {px.shape[1]}x{px.shape[0]}, expected {size}x{size}")
    return px


# --- one material -----------------------------------------------------------------------

def measurement_preset(material_preset, size, falloff):
    with open(material_preset) as f:
        preset = json.load(f)
    preset["scene"] = {
        "ambient": [0, 0, 0],  # glTF has no ambient light
        "lights": [{"type": "point", "position": [3, 3, 4], "diffuse": [1, 1, 1], "specular": [1, 1, 1]}],
        "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 35},
        "mesh": {"shape": "sphere", "stacks": 96, "slices": 192},
        "render": {"width": size, "height": size, "background": [0, 0, 0]},
    }
    if falloff == "inverse-square":
        # glTF's punctual lights fall off with 1/d^2: so does this one (c3 = 1), as bright at the
        # target (d^2 = 34) as the default light of c1 = 1, whose constant strength glTF cannot draw.
        preset["scene"]["lights"][0].update({"attenuation": {"c1": 0, "c2": 0, "c3": 1}, "intensity": 34})
    return preset


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"look.py: {' '.join(cmd)}: exit {r.returncode}\n{r.stderr}")


def cycles_render(gltf_path, exr_path, size, samples):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=gltf_path)  # default lighting mode: "Standard" (SPEC)
    scene = bpy.context.scene
    for obj in scene.objects:
        if obj.type == "LIGHT":
            obj.data.shadow_soft_size = 0.0  # glTF lights are punctual
        if obj.type == "CAMERA":
            scene.camera = obj
    world = bpy.data.worlds.new("black")
    world.color = (0, 0, 0)
    world.use_nodes = False
    scene.world = world
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = samples
    scene.cycles.use_denoising = False
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.max_bounces = 1
    scene.render.threads_mode = "FIXED"
    scene.render.threads = 2
    scene.render.resolution_x = size
    scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = True
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.filepath = exr_path
    bpy.ops.render.render(write_still=True)


def measure(name, material_preset, mapping, args):
    work = os.path.join(args.out, args.falloff, name)
    os.makedirs(work, exist_ok=True)
    preset = measurement_preset(material_preset, args.size, args.falloff)
    preset_path = os.path.join(work, "preset.json")
    with open(preset_path, "w") as f:
        json.dump(preset, f, indent=1)
    reference = os.path.join(work, "shadelab.exr")
    if not os.path.exists(reference):
        run([args.shadelab, "render", preset_path, "-o", reference, "-q"])
    gltf_path = os.path.join(work, mapping + ".gltf")
    run([args.shadelab, "export", preset_path, "-o", gltf_path, "--lights", "--mesh", "sphere", "-q"])
    remap(gltf_path, preset["material"], mapping)
    exr_path = os.path.join(work, mapping + "-cycles.exr")
    cycles_render(os.path.abspath(gltf_path), os.path.abspath(exr_path), args.size, args.samples)
    ours = load_pixels(os.path.abspath(reference), args.size)
    theirs = load_pixels(os.path.abspath(exr_path), args.size)
    # Over the sphere: where Cycles' coverage is whole (its pixel filter softens the rim).
    inside = theirs[..., 3] > 0.999
    de = np.linalg.norm(lab(ours[..., :3]) - lab(theirs[..., :3]), axis=-1)[inside]
    return float(de.mean()), float(np.percentile(de, 95))


def main():
    args = arguments()
    table = os.path.join(SOURCE, "presets", "materials")
    names = [n.strip() for n in args.materials.split(",") if n.strip()] or \
        sorted(f[:-5] for f in os.listdir(table) if f.endswith(".json"))
    mappings = [m.strip() for m in args.mappings.split(",")]
    for m in mappings:
        if m not in MAPPINGS:
            print(f"look.py: --mappings: unknown mapping {m!r} (known: {', '.join(MAPPINGS)})", file=sys.stderr)
            sys.exit(2)
    results = {}
    for name in names:
        path = os.path.join(table, name + ".json")
        if not os.path.exists(path):
            print(f"look.py: --materials: {path} does not exist", file=sys.stderr)
            sys.exit(2)
        results[name] = {m: measure(name, path, m, args) for m in mappings}
        row = "  ".join(f"{m} {v[0]:5.1f} {v[1]:5.1f}" for m, v in results[name].items())
        print(f"look: {name:15s} {row}", flush=True)
    with open(os.path.join(args.out, args.falloff, "look.json"), "w") as f:
        json.dump(results, f, indent=1)
    print("| material | " + " | ".join(f"{m} mean | {m} p95" for m in mappings) + " |")
    print("| --- |" + " ---: | ---: |" * len(mappings))
    for name, row in results.items():
        print(f"| {name} | " + " | ".join(f"{v[0]:.1f} | {v[1]:.1f}" for v in row.values()) + " |")
    missed = [n for n, row in results.items() if row[mappings[0]][0] > 6 or row[mappings[0]][1] > 15]
    if missed:
        print(f"look: {len(missed)} of {len(names)} miss the goal (mean <= 6, p95 <= 15) with "
              f"{mappings[0]}: {', '.join(missed)}")
    status = 1 if args.goal and missed else 0
    with open(os.path.join(args.out, "status"), "w") as f:  # Blender's own exit code is not the script's
        f.write(f"{status}\n")
    sys.exit(status)


main()
