"""`cmake --install` puts the package where Debian's Python finds it under the
prefix (lib/python3/dist-packages under /usr, lib/python3.X/dist-packages under
/usr/local and elsewhere), and the installed package finds the installed
shipped presets."""
import os
import shutil
import subprocess
import sys

import pytest

BUILD = os.environ.get("SHADELAB_BUILD_DIR")
needs_build = pytest.mark.skipif(not BUILD or not shutil.which("cmake"), reason="needs SHADELAB_BUILD_DIR and cmake")
VERSIONED = f"python{sys.version_info.major}.{sys.version_info.minor}"


def install(prefix):
    subprocess.run(["cmake", "--install", BUILD, "--prefix", str(prefix)], check=True, capture_output=True)


def interpreter_path():
    """The folders Debian's interpreter searches, asked of the interpreter itself."""
    out = subprocess.run(["/usr/bin/python3", "-c", "import site; print('\\n'.join(site.getsitepackages()))"],
                         capture_output=True, text=True, check=True, env={"PATH": "/usr/bin:/bin"})
    return out.stdout.splitlines()


@needs_build
@pytest.mark.parametrize("prefix, folder", [
    ("usr/local", f"lib/{VERSIONED}/dist-packages"),  # the default of make install
    ("usr", "lib/python3/dist-packages"),              # the .deb's prefix
])
def test_the_package_goes_where_debian_python_searches_that_prefix(tmp_path, prefix, folder):
    install(tmp_path / prefix)
    assert (tmp_path / prefix / folder / "shadelab" / "__init__.py").exists()
    assert not (tmp_path / prefix / "lib" / ("python3" if "." in folder else VERSIONED)).exists()
    # The same folder under the real prefix is one the interpreter searches.
    if os.path.exists("/usr/bin/python3"):
        assert f"/{prefix}/{folder}" in interpreter_path()


@needs_build
def test_installed_package_imports_and_finds_its_presets(tmp_path):
    prefix = tmp_path / "prefix"
    install(prefix)
    package = prefix / "lib" / VERSIONED / "dist-packages"
    assert (package / "shadelab" / "__init__.pyi").exists()
    env = {k: v for k, v in os.environ.items() if k not in ("SHADELAB_PRESETS_DIR", "PYTHONPATH")}
    env["PYTHONPATH"] = str(package)
    code = ("import shadelab; lib = shadelab.library(); print(shadelab.__file__); print(lib.shipped_dir); "
            "print(shadelab.load('gold').name)")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    module, shipped, name = out.stdout.splitlines()
    assert module.startswith(str(package))
    assert os.path.realpath(shipped) == os.path.realpath(prefix / "share" / "shadelab" / "presets")
    assert name
