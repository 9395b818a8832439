#!/usr/bin/python3
"""Opens the viewer (`itplan plan --html`, and `itplan render --out FILE.html`)
in headless Chromium, offline, at three times given as #t=SECONDS, and checks
from the screenshots' pixels that every robot stands where plan.json's
schedule has it at that time, in its type's colour, and that the map lies
where the scenario's world does. Also: the file needs no network.

With --min-pixels N, each robot must also cover at least N pixels of its
type's colour around where it stands: on a map of kilometres the viewer
draws robots larger than their footprints, or nobody would see them.

With --hostile-names, the scenario and its robots are renamed first to
names holding "<!--<script>", which would put the HTML tokenizer in its
double-escaped state inside the embedded JSON and keep the viewer from ever
starting: the robots must still be drawn where the schedule has them.

Usage: check_viewer.py ITPLAN CHROMIUM SCENARIO WORKDIR [--hostile-names] [--min-pixels N]
"""
import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

from PIL import Image

CONTROLS = 48  # the viewer's layout: controls above the map, the map at the left edge
SVG = "{http://www.w3.org/2000/svg}"


def pose_at(trajectory, t):
    """The schedule's pose at t: linear between samples, heading the shorter way round."""
    if t <= trajectory[0][0]:
        return trajectory[0][1:]
    for a, b in zip(trajectory, trajectory[1:]):
        if a[0] <= t <= b[0]:
            u = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 1.0
            d = math.atan2(math.sin(b[3] - a[3]), math.cos(b[3] - a[3]))
            return [a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]), a[3] + u * d]
    return trajectory[-1][1:]


def hex_rgb(text):
    return tuple(int(text[i:i + 2], 16) for i in (1, 3, 5))


def near(pixel, colour, tolerance):
    return all(abs(p - c) <= tolerance for p, c in zip(pixel[:3], colour))


def screenshot(chromium, html, t, size, out):
    run = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                          "--host-resolver-rules=MAP * ~NOTFOUND", f"--window-size={size[0]},{size[1]}",
                          "--virtual-time-budget=5000", f"--screenshot={out}", f"file://{html}#t={t}"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and os.path.exists(out), f"chromium failed: {run.stderr[-2000:]}"
    return Image.open(out).convert("RGB")


def coloured_pixels(image, centre, colour, half):
    """Pixels of `colour` (within 40 a channel) in the square of side 2 * half around `centre`."""
    u0, v0 = int(round(centre[0])), int(round(centre[1]))
    count = 0
    for u in range(max(0, u0 - half), min(image.width, u0 + half + 1)):
        for v in range(max(0, v0 - half), min(image.height, v0 + half + 1)):
            count += near(image.getpixel((u, v)), colour, 40)
    return count


def check(chromium, html, plan, workdir, tag, min_pixels=0):
    text = open(html).read()
    # Self-contained: nothing fetched (the only URL is the SVG namespace).
    urls = set(re.findall(r"https?://[^\s\"'<>)]+", text)) - {"http://www.w3.org/2000/svg"}
    assert not urls, f"{html} refers to {urls}"
    assert not re.search(r"<(script|link|img)[^>]+(src|href)=", text), f"{html} loads a file"
    scene, px, size = frame_of(text, plan["world_bounds"])
    robots = plan["schedule"]["robots"]
    types = {r["name"]: scene["types"][r["type"]] for r in scene["robots"]}
    makespan = plan["schedule"]["makespan"]
    problems = []
    for fraction in (0.25, 0.5, 0.8):
        t = round(makespan * fraction, 2)
        image = screenshot(chromium, html, t, size, os.path.join(workdir, f"{tag}-t{t}.png"))
        for r in robots:
            x, y, theta = pose_at(r["trajectory"], t)
            kind, scale = types[r["robot"]], scene["frame"]["scale"]
            problems += robot_problems(image, px, kind, r["robot"], (x, y, theta), f"{tag} t={t}", scale)
            if min_pixels:
                # A square that holds the robot as drawn.
                half = int(math.ceil(kind["radius"] * drawn_scale(kind, scale))) + 2
                n = coloured_pixels(image, px(x, y), hex_rgb(types[r["robot"]]["colour"]), half)
                if n < min_pixels:
                    problems.append(f"{tag} t={t}: {r['robot']} covers {n} pixels of its colour, fewer than "
                                    f"{min_pixels}")
    return problems


def drawn_scale(kind, scale):
    """Pixels a metre of a robot of this type is drawn at: the map's scale, or more
    where the robot would be under 10 px in bounding radius or 8 px wide (docs/formats.md)."""
    width = 2 * kind["circle"] if "circle" in kind else (max(p[1] for p in kind["polygon"]) -
                                                         min(p[1] for p in kind["polygon"]))
    return max(scale, 10 / kind["radius"], 8 / width)


def robot_problems(image, px, kind, name, pose, where, scale):
    """Whether the robot is drawn at the pose in its type's colour: a problem, or none."""
    x, y, theta = pose
    # Behind the centre (the payload's diamond and its outline sit on
    # it, the bow ahead): three quarters of the way to the stern, as drawn.
    back = 0.6 * kind["circle"] if "circle" in kind else 0.75 * max(p[0] for p in kind["polygon"])
    back *= drawn_scale(kind, scale) / scale
    u, v = px(x - back * math.cos(theta), y - back * math.sin(theta))
    pixel = image.getpixel((int(round(u)), int(round(v))))
    if near(pixel, hex_rgb(kind["colour"]), 40):
        return []
    return [f"{where}: {name} should stand at ({x:.2f}, {y:.2f}) [pixel ({u:.0f}, {v:.0f})] in {kind['colour']}, "
            f"found {pixel}"]


def frame_of(text, bounds):
    """The viewer's scene, the world-to-pixel map of its screenshots, and the window size that shows it all."""
    scene = json.loads(re.search(r'<script id="scene" type="application/json">(.*?)</script>', text, re.S).group(1))
    base = re.search(r'<div id="base">(.*?)</div>', text, re.S).group(1)
    svg = ET.fromstring(base)
    width, height = float(svg.get("width")), float(svg.get("height"))
    # The map's frame, from the SVG itself: the default terrain is the world's bounds.
    terrain = next(g for g in svg.iter(SVG + "g") if g.get("class") == "terrain")
    corners = [tuple(map(float, p.split(","))) for p in terrain.find(SVG + "path").get("d").strip("MZ").split("L")]
    x0, x1 = min(c[0] for c in corners), max(c[0] for c in corners)
    y0, y1 = min(c[1] for c in corners), max(c[1] for c in corners)
    sx, sy = (x1 - x0) / (bounds[2] - bounds[0]), (y1 - y0) / (bounds[3] - bounds[1])
    assert abs(sx - sy) < 1e-6 * sx, f"the map is not drawn to scale: {sx} against {sy}"

    def px(x, y):
        return x0 + (x - bounds[0]) * sx, CONTROLS + y0 + (bounds[3] - y) * sy

    return scene, px, (int(width) + 20, int(CONTROLS + height + 220))


def hostile_copy(scenario, workdir):
    """The scenario with its name and its robots' names ending in "<!--<script>"."""
    text = open(scenario).read()
    text = re.sub(r"^name: (.+)$", r'name: "\1<!--<script>"', text, count=1, flags=re.M)
    text = re.sub(r"^(\s*- \{name: )([A-Za-z0-9_]+),", r'\1"\2<!--<script>",', text, flags=re.M)
    assert text.count("<!--<script>") >= 2, "the scenario has no name or robots to rename"
    path = os.path.join(workdir, "hostile.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def main():
    exe, chromium, scenario, workdir = sys.argv[1:5]
    options = sys.argv[5:]
    min_pixels = int(options[options.index("--min-pixels") + 1]) if "--min-pixels" in options else 0
    os.makedirs(workdir, exist_ok=True)
    if "--hostile-names" in sys.argv[5:]:
        scenario = hostile_copy(scenario, workdir)
    run = subprocess.run([exe, "plan", scenario, "--out", workdir, "--html", "--no-roadmap"], capture_output=True,
                         text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    plan = json.load(open(os.path.join(workdir, "plan.json")))
    validate = subprocess.run([exe, "validate", scenario], capture_output=True, text=True)
    bounds = re.search(r"world: ([0-9.]+) m x ([0-9.]+) m from \(([-0-9.]+), ([-0-9.]+)\)", validate.stdout)
    w, h, bx, by = map(float, bounds.groups())
    plan["world_bounds"] = [bx, by, bx + w, by + h]
    problems = check(chromium, os.path.abspath(os.path.join(workdir, "plan.html")), plan, workdir, "plan", min_pixels)

    # render --plan ... --out FILE.html: the same viewer from plan.json.
    rendered = os.path.abspath(os.path.join(workdir, "rendered.html"))
    run = subprocess.run([exe, "render", scenario, "--plan", os.path.join(workdir, "plan.json"), "--out", rendered],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    problems += check(chromium, rendered, plan, workdir, "render", min_pixels)
    assert not problems, "\n".join(problems)
    print("viewer ok:", len(plan["schedule"]["robots"]), "robots at 3 times, twice")


if __name__ == "__main__":
    main()
