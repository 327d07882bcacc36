"""`cmake --install` puts the package where Python finds it under the prefix,
and the installed package finds the installed shipped presets."""
import os
import shutil
import subprocess
import sys

import pytest

BUILD = os.environ.get("SHADELAB_BUILD_DIR")


@pytest.mark.skipif(not BUILD or not shutil.which("cmake"), reason="needs SHADELAB_BUILD_DIR and cmake")
def test_installed_package_imports_and_finds_its_presets(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", BUILD, "--prefix", str(prefix)], check=True, capture_output=True)
    package = prefix / "lib" / "python3" / "dist-packages"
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
