#!/usr/bin/python3
"""Renders a parameter sweep of one preset on Dask: kd hue x shininess x ks.

    python3 examples/sweep_dask.py --count 48 --size 256 --out sweep/
    python3 examples/sweep_dask.py --count 1000 --size 256 --out sweep/ --scheduler tcp://head:8786

Without --scheduler it starts a LocalCluster of one worker process per core
(--workers K to choose). Each image is rendered on a worker and sent back; this
process writes DIR/NNNN.png (each carrying its preset in the metadata, so that
`shadelab import DIR/0007.png` gives it back) and DIR/manifest.csv, one row per
image: its parameters, its file, and its status. A task that fails is retried
(--retries); one that still fails is reported, listed in the manifest with its
error, and the exit status is 1. See docs/python.md.
"""
import argparse
import colorsys
import csv
import math
import os
import sys
import time


def sweep(base, count):
    """`count` parameter sets around the base preset: kd's hue turned (its
    lightness and saturation kept), shininess on a log scale, ks scaled."""
    side = max(1, math.ceil(count ** (1 / 3)))
    base_kd = base.material.kd
    base_ks = base.material.ks
    lightness, saturation = colorsys.rgb_to_hls(*base_kd)[1:]
    saturation = max(saturation, 0.6)  # a grey base still shows the hues
    rows = []
    for index in range(count):
        h, s, k = index % side, (index // side) % side, index // (side * side)
        hue = h / side
        shininess = 4.0 * (512.0 / 4.0) ** (s / max(side - 1, 1))
        ks_scale = (k + 1) / max(math.ceil(count / (side * side)), 1)
        kd = colorsys.hls_to_rgb(hue, lightness, saturation)
        ks = [min(1.0, c * ks_scale) for c in base_ks]
        rows.append({
            "index": index, "file": f"{index:04d}.png", "hue": round(hue, 6),
            "kd": [round(c, 6) for c in kd], "shininess": round(shininess, 4), "ks": [round(c, 6) for c in ks],
        })
    return rows


def render_task(preset_text, row, size, fail_marker=None):
    """Runs on a worker: the preset with the row's parameters, rendered and
    encoded as the PNG `shadelab render` writes. Returns (row, PNG bytes)."""
    import tempfile

    import shadelab

    if fail_marker and not os.path.exists(fail_marker):
        open(fail_marker, "w").close()
        raise RuntimeError(f"injected failure of image {row['index']} (--inject-failure)")
    p = shadelab.loads(preset_text, source=f"sweep[{row['index']}]")
    p.material.kd = row["kd"]
    p.material.shininess = row["shininess"]
    p.material.ks = row["ks"]
    p.name = f"{p.name} sweep {row['index']}".strip()
    radiance = shadelab.render(p, size, size, threads=1)  # one image per worker process
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, row["file"])
        shadelab.write_image(path, radiance, preset=p)
        with open(path, "rb") as f:
            return row, f.read()


def write_atomically(path, data):
    temporary = path + ".part"
    with open(temporary, "wb") as f:
        f.write(data)
    os.replace(temporary, path)


def write_manifest(out, rows, status):
    path = os.path.join(out, "manifest.csv")
    with open(path + ".part", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["index", "file", "hue", "kd_r", "kd_g", "kd_b", "shininess", "ks_r", "ks_g", "ks_b",
                         "status", "error"])
        for row in rows:
            state, error = status.get(row["index"], ("missing", ""))
            writer.writerow([row["index"], row["file"] if state == "ok" else "", row["hue"], *row["kd"],
                             row["shininess"], *row["ks"], state, error])
    os.replace(path + ".part", path)


def progress(done, failed, total, start):
    rate = done / max(time.monotonic() - start, 1e-9)
    print(f"\r{done}/{total} images, {failed} failed, {rate:.1f} images/s", end="", file=sys.stderr, flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--count", type=int, required=True, help="how many images")
    parser.add_argument("--size", type=int, default=256, help="width and height in pixels")
    parser.add_argument("--out", required=True, help="the folder of the images and manifest.csv (created)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=os.cpu_count(), help="LocalCluster workers (default: one per core)")
    where.add_argument("--scheduler", help="the address of a running dask-scheduler, e.g. tcp://head:8786")
    parser.add_argument("--preset", default="gold", help="the base preset: a library name or a file (default gold)")
    parser.add_argument("--retries", type=int, default=2, help="times a failed task is tried again (default 2)")
    parser.add_argument("--inject-failure", type=int, metavar="INDEX",
                        help="make image INDEX fail on its first try (to see the retry work)")
    args = parser.parse_args()
    if args.count < 1 or args.size < 1:
        parser.error("--count and --size must be at least 1")

    import shadelab
    from dask.distributed import Client, LocalCluster, as_completed

    base = shadelab.load(args.preset)
    rows = sweep(base, args.count)
    os.makedirs(args.out, exist_ok=True)
    marker = os.path.abspath(os.path.join(args.out, ".injected-failure")) if args.inject_failure is not None else None
    if marker and os.path.exists(marker):
        os.remove(marker)

    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    print(f"rendering {args.count} images of {args.size}x{args.size} on {len(client.scheduler_info()['workers'])} "
          f"workers ({client.scheduler.address})", file=sys.stderr)

    text = base.dumps()
    start = time.monotonic()
    futures = [client.submit(render_task, text, row, args.size,
                             marker if row["index"] == args.inject_failure else None,
                             key=f"shadelab-sweep-{row['index']}-{os.getpid()}", retries=args.retries, pure=False)
               for row in rows]
    index_of = {f.key: row["index"] for f, row in zip(futures, rows)}
    status, done, failed = {}, 0, 0
    for future in as_completed(futures):
        index = index_of[future.key]
        try:
            row, png = future.result()
            write_atomically(os.path.join(args.out, row["file"]), png)
            status[index] = ("ok", "")
        except Exception as error:  # reported, listed in the manifest, never silently lost
            failed += 1
            status[index] = ("failed", f"{type(error).__name__}: {error}")
            print(f"\nimage {index} failed after {args.retries} retries: {error}", file=sys.stderr)
        done += 1
        progress(done - failed, failed, args.count, start)
    elapsed = time.monotonic() - start
    print(file=sys.stderr)
    write_manifest(args.out, rows, status)
    print(f"{args.count - failed} images in {elapsed:.2f} s: {(args.count - failed) / elapsed:.1f} images/s; "
          f"{failed} failed; manifest {os.path.join(args.out, 'manifest.csv')}", file=sys.stderr)
    client.close()
    if cluster:
        cluster.close()
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
