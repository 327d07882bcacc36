#!/usr/bin/python3
"""What the Python API costs over core (docs/python.md), run by `make bench`:

  - shadelab.render() at 512x512 against the same C++ work timed in C++
    (shadelab._cpp_render_seconds: mesh, renderer, image, on the same pool);
    the budget is 5 % + 50 us.
  - `import shadelab` in a fresh interpreter; the budget is 30 ms.

Prints the numbers; exits 1 when a budget is exceeded.

With --throughput it measures instead images/s for the same 1000 presets of
examples/sweep_dask.py at 256x256, written as PNG files: `shadelab render
--jobs 2` over the preset files, a Python loop of render() + write_image(), and
the sweep on a LocalCluster of 2 workers; it prints docs/BENCHMARKS.md's table.

Usage: python_overhead.py [BUILD_DIR] [--throughput]   (default build/release)
"""
import os
import statistics
import subprocess
import sys
import time

ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
BUILD = ARGS[0] if ARGS else os.path.join(os.path.dirname(__file__), "..", "build", "release")
PACKAGE_DIR = os.path.abspath(os.path.join(BUILD, "python"))
sys.path.insert(0, PACKAGE_DIR)
SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
os.environ.setdefault("SHADELAB_PRESETS_DIR", os.path.join(SOURCE, "presets"))

import shadelab  # noqa: E402
from shadelab import _shadelab  # noqa: E402  (its benchmark helper)

SIZE, CALLS, ROUNDS = 512, 20, 7


def python_seconds(preset):
    times = []
    for _ in range(CALLS):
        start = time.perf_counter()
        shadelab.render(preset, SIZE, SIZE)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def import_seconds():
    code = "import time; t = time.perf_counter(); import shadelab; print(time.perf_counter() - t)"
    env = dict(os.environ, PYTHONPATH=PACKAGE_DIR)
    runs = [float(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                                 check=True).stdout) for _ in range(11)]
    return statistics.median(runs)


def throughput(count=1000, size=256):
    import importlib.util
    import platform
    import tempfile

    spec = importlib.util.spec_from_file_location("sweep_dask", os.path.join(SOURCE, "examples", "sweep_dask.py"))
    sweep_dask = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(sweep_dask)
    base = shadelab.load("gold")
    rows = sweep_dask.sweep(base, count)
    presets = []
    for row in rows:
        p = base.copy()
        p.material.kd, p.material.shininess, p.material.ks = row["kd"], row["shininess"], row["ks"]
        p.set("width", size)
        p.set("height", size)
        presets.append(p)
    results = []
    with tempfile.TemporaryDirectory() as work:
        inputs = os.path.join(work, "presets")
        os.makedirs(inputs)
        for row, p in zip(rows, presets):
            p.save(os.path.join(inputs, f"{row['index']:04d}.json"))
        exe = os.path.join(BUILD, "editor", "shadelab")
        start = time.perf_counter()
        subprocess.run([exe, "render", inputs, "--out-dir", os.path.join(work, "cli"), "--jobs", "2", "--quiet"],
                       check=True)
        results.append(("`shadelab render --jobs 2`", count / (time.perf_counter() - start), ""))

        out = os.path.join(work, "loop")
        os.makedirs(out)
        start = time.perf_counter()
        for row, p in zip(rows, presets):
            shadelab.write_image(os.path.join(out, row["file"]), shadelab.render(p), preset=p)
        results.append(("Python loop: `render()` + `write_image()`", count / (time.perf_counter() - start),
                        "one image at a time, its rows on the 2-thread pool"))

        start = time.perf_counter()
        run = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "sweep_dask.py"), "--count",
                              str(count), "--size", str(size), "--out", os.path.join(work, "dask"), "--workers", "2"],
                             env=dict(os.environ, PYTHONPATH=PACKAGE_DIR), capture_output=True, text=True,
                             check=True)
        total = time.perf_counter() - start
        rate = [line for line in run.stderr.splitlines() if "images/s;" in line][-1]
        results.append(("`examples/sweep_dask.py`, LocalCluster of 2 workers", count / total,
                        f"the whole run, cluster start included; rendering alone: {rate.split(': ')[1].split(';')[0]}"))
    commit = subprocess.run(["git", "-C", SOURCE, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    print(f"{count} presets at {size}x{size}, PNG files; {time.strftime('%Y-%m-%d')}, commit {commit}, "
          f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}\n")
    print("| how | images/s | note |\n| --- | ---: | --- |")
    for how, rate, note in results:
        print(f"| {how} | {rate:.1f} | {note} |")
    return 0


def main():
    if "--throughput" in sys.argv:
        return throughput()
    preset = shadelab.load("gold")
    shadelab.render(preset, SIZE, SIZE)  # the pool and the page cache warm
    python, cpp = [], []
    for _ in range(ROUNDS):  # interleaved, so that drift in the machine's load hits both alike
        cpp.append(_shadelab._cpp_render_seconds(preset, SIZE, SIZE, CALLS))
        python.append(python_seconds(preset))
    t_cpp, t_py = statistics.median(cpp), statistics.median(python)
    overhead = t_py - t_cpp
    budget = 0.05 * t_cpp + 50e-6
    t_import = import_seconds()
    ok_render, ok_import = overhead <= budget, t_import <= 0.030
    print(f"render {SIZE}x{SIZE}: C++ {t_cpp * 1e3:.3f} ms, Python {t_py * 1e3:.3f} ms, "
          f"overhead {overhead * 1e6:+.0f} us (budget {budget * 1e6:.0f} us = 5 % + 50 us): "
          f"{'ok' if ok_render else 'OVER BUDGET'}")
    print(f"import shadelab: {t_import * 1e3:.1f} ms (budget 30 ms): {'ok' if ok_import else 'OVER BUDGET'}")
    return 0 if ok_render and ok_import else 1


if __name__ == "__main__":
    sys.exit(main())
