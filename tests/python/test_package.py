"""The package itself: help() that says what a call does, type stubs beside
the modules, and an import that loads neither OpenImageIO nor numpy (they are
loaded on the first call that needs them)."""
import pathlib
import subprocess
import sys

import shadelab


def test_help_of_render_documents_the_contract():
    doc = shadelab.render.__doc__
    for words in ("float32", "(height, width, 3)", "GIL", "threads", "display()"):
        assert words in doc


def test_every_public_name_has_a_docstring():
    for name in shadelab.__all__:
        assert getattr(shadelab, name).__doc__, name


def test_stubs_name_every_public_name():
    package = pathlib.Path(shadelab.__file__).parent
    stubs = (package / "__init__.pyi").read_text()
    assert (package / "py.typed").exists()
    for name in shadelab.__all__:
        assert f"def {name}(" in stubs or f"class {name}" in stubs, name


def test_import_loads_neither_openimageio_nor_numpy():
    code = ("import sys, shadelab; maps = open('/proc/self/maps').read(); "
            "print('OpenImageIO' in maps, 'numpy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]
