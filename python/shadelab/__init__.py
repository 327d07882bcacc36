"""Shadelab from Python: Phong / Blinn-Phong presets, rendered by Shadelab's CPU renderer.

    import shadelab
    p = shadelab.load("gold")                 # a library name or a preset file
    p.material.kd = (0.8, 0.2, 0.1)           # checked against the field table
    radiance = shadelab.render(p, 256, 256)   # float32 (256, 256, 3), linear
    pixels = shadelab.display(radiance, overflow=p)   # uint8, the CLI's PNG bytes
    shadelab.write_image("red-gold.png", radiance, preset=p)

See docs/python.md. Errors: ValueError for input that cannot be used (naming the
file and the field), OSError for files that cannot be read or written.
"""

import os as _os

from ._shadelab import (  # noqa: F401
    Field,
    FieldGroup,
    Library,
    LibraryEntry,
    LightList,
    Preset,
    __version__,
    display,
    export_gltf,
    export_mtl,
    field,
    fields,
    library,
    load,
    loads,
    render,
    validate_file,
)

__all__ = [
    "Field", "FieldGroup", "Library", "LibraryEntry", "LightList", "Preset",
    "display", "export_gltf", "export_mtl", "field", "fields", "import_file", "library",
    "load", "loads", "render", "validate_file", "write_image",
]


def _image_files():
    # OpenImageIO's libraries take longer to load than the rest of the package:
    # they are loaded on the first call that needs them.
    from . import _files as files
    return files


def write_image(path, image, preset=None, *, bits=8):
    """Writes an image file as `shadelab render` writes it; the format follows the extension.

    image: the float32 radiance of render(), or the uint8 display pixels of display().
        Radiance goes as it is to a float format (.exr, .hdr); for any other format
        the preset's overflow rule (clamp without a preset) is applied first, and in
        the preset's linear colour space the sRGB encoding, so
        write_image("a.png", render(p), p) writes the PNG `shadelab render` writes.
    preset: stored in the file's metadata (PNG and OpenEXR keep it), so that
        import_file() and `shadelab import` give it back.
    bits: 8 or 16, for PNG and TIFF.
    The file is replaced atomically. OSError when it cannot be written.
    """
    _image_files().write_image(_os.fspath(path), image, preset, bits)


def import_file(path):
    """The presets a file holds, as `shadelab import` reads them -> list[Preset].

    .mtl: one material preset per newmtl; .gltf/.glb: one per material (each
    that cannot be imported is a warning); .png/.exr: the preset `shadelab render`
    stored in the image. What the format clamps or drops is reported as a warning.
    OSError when the file is missing, ValueError when it holds no preset.
    """
    return _image_files().import_file(_os.fspath(path))
