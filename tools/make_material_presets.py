#!/usr/bin/env python3
"""Writes presets/materials/<name>.json from the classic OpenGL material table.

The table is the one of teapots.c (Mark J. Kilgard, 1994), the "teapots" plate
of the OpenGL Programming Guide. Its shininess column is a fraction of 128
(teapots.c passes shininess * 128 to GL_SHININESS), so n = fraction * 128.

    tools/make_material_presets.py CSV [OUT_DIR]

The files are written in Shadelab's canonical layout (docs/presets.md), so the
shipped-preset round-trip test holds byte for byte.
"""
import csv
import json
import sys
from pathlib import Path


def number(x):
    # The canonical form: integral values without ".0", otherwise the shortest round trip.
    if x == int(x) and abs(x) < 2**53:
        return str(int(x))
    return repr(x)


def vec3(values):
    return "[" + ", ".join(number(v) for v in values) + "]"


def main():
    csv_path = Path(sys.argv[1])
    out = Path(sys.argv[2] if len(sys.argv) > 2 else "presets/materials")
    out.mkdir(parents=True, exist_ok=True)
    rows = [line for line in csv_path.read_text().splitlines() if line and not line.startswith("#")]
    for row in csv.DictReader(rows):
        name = row["name"]
        fraction = float(row["shininess_fraction"])
        shininess = fraction * 128
        title = name[0].upper() + name[1:]
        description = (
            f"{title} from the classic OpenGL material table: teapots.c (Mark J. Kilgard, 1994), "
            f"the teapots plate of the OpenGL Programming Guide. Shininess {row['shininess_fraction']} x 128 "
            f"= {number(shininess)}. Seen as in the book with the rig \"teapots\"."
        )
        ka = [float(row[f"ka_{c}"]) for c in "rgb"]
        kd = [float(row[f"kd_{c}"]) for c in "rgb"]
        ks = [float(row[f"ks_{c}"]) for c in "rgb"]
        text = (
            "{\n"
            '  "shadelab": 1,\n'
            f'  "name": {json.dumps(title)},\n'
            f'  "description": {json.dumps(description)},\n'
            '  "material": {\n'
            f'    "ka": {vec3(ka)},\n'
            f'    "kd": {vec3(kd)},\n'
            f'    "ks": {vec3(ks)},\n'
            f'    "shininess": {number(shininess)}\n'
            "  }\n"
            "}\n"
        )
        (out / (name.replace(" ", "-") + ".json")).write_text(text)


if __name__ == "__main__":
    main()
