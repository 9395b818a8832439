#!/usr/bin/env python3
"""The East River example against the NYC borough boundaries it came from.

Usage: check_nyc_map.py ITPLAN SOURCE_DIR WORK_DIR

Where python3-geopandas ships nybb_16a.zip: re-runs the import-map command
that examples/east-river.yaml records and checks that the shipped world is
byte for byte what the zip gives; then compares the imported land with an
independent reference (geopandas and shapely reprojecting and clipping the
same boroughs): the two areas and their symmetric difference. Finally plans
the example. Exits 77 (skipped) without the zip.
"""
import os
import re
import subprocess
import sys

ZIP = "/usr/lib/python3/dist-packages/geopandas/datasets/nybb_16a.zip"


def world_section(text):
    lines = text.splitlines()
    start = lines.index("world:")
    end = next((i for i in range(start + 1, len(lines)) if lines[i] and not lines[i].startswith(" ")), len(lines))
    return "\n".join(lines[start:end]).strip()


def main():
    itplan, source_dir, work = sys.argv[1:4]
    if not os.path.exists(ZIP):
        print(f"skipped: {ZIP} is not installed (python3-geopandas)")
        return 77
    import geopandas
    import shapely.affinity
    import shapely.geometry
    import shapely.ops
    import yaml
    from pyproj import Transformer

    os.makedirs(work, exist_ok=True)
    example = os.path.join(source_dir, "examples", "east-river.yaml")
    shipped = open(example).read()
    command = re.search(r"^#   itplan (import-map .*)$", shipped, re.M).group(1).split()
    command = [a.replace("NYBB", ZIP) for a in command]
    out = os.path.join(work, "east-river-map.yaml")
    r = subprocess.run([itplan] + command + ["--out", out], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    fresh = open(out).read()
    assert world_section(fresh) == world_section(shipped), "the shipped world is not what the zip gives"

    world = yaml.safe_load(fresh)["world"]
    assert world["georef"]["crs"] == "EPSG:32618", world["georef"]
    ox, oy = world["georef"]["origin"]
    ours = shapely.ops.unary_union([
        shapely.geometry.Polygon(r["polygon"], r.get("holes", [])) for r in world["terrain"] if r["kind"] == "land"])

    # The reference: the boroughs in UTM 18N, clipped to the box's image's envelope, shifted by the origin.
    bbox = [float(v) for v in command[command.index("--bbox") + 1:][:4]]
    boroughs = geopandas.read_file("zip://" + ZIP).to_crs(32618)
    to_utm = Transformer.from_crs(2263, 32618, always_xy=True)
    corners = [to_utm.transform(x, y) for x in (bbox[0], bbox[2]) for y in (bbox[1], bbox[3])]
    land = shapely.ops.unary_union(list(boroughs.geometry))
    land = shapely.affinity.translate(land, -ox, -oy)
    box = shapely.geometry.box(0, 0, world["bounds"][2], world["bounds"][3])
    reference = land.intersection(box)
    # The box's corners lie on the rectangle's edges (it is the image's envelope).
    xs = [c[0] - ox for c in corners]
    ys = [c[1] - oy for c in corners]
    assert min(xs) > -1 and max(xs) < world["bounds"][2] + 1 and min(ys) > -1 and max(ys) < world["bounds"][3] + 1

    ratio = ours.area / reference.area
    difference = ours.symmetric_difference(reference).area / reference.area
    print(f"land {ours.area / 1e6:.4f} km² imported, {reference.area / 1e6:.4f} km² reference "
          f"(ratio {ratio:.5f}); symmetric difference {100 * difference:.3f}% of it")
    assert abs(ratio - 1) < 0.002, ratio  # 2 m simplification on 28 km of shore
    assert difference < 0.005, difference

    # And the example plans.
    plan_dir = os.path.join(work, "east-river-plan")
    r = subprocess.run([itplan, "plan", example, "--out", plan_dir, "--no-roadmap"], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "east-river: solved" in r.stdout, r.stdout
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
