#!/usr/bin/env python3
"""Checks that plan.svg and timeline.svg read well on a world of tens of
kilometres and a schedule of hours, rendered by librsvg: the map's axes in
km with short numbers, every robot's footprint showing as at least
MIN_PIXELS pixels of its type's colour (at true size a truck is a hundredth
of a pixel), the timeline's ticks, makespan and titles on a clock
(h:mm:ss) and the events' times in seconds under an hour and on a clock
from one, every hand-off labelled on both its bars.

Usage: check_picture_scales.py ITPLAN RSVG_CONVERT SCENARIO WORKDIR
"""
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import picture_layout
from picture_layout import SVG, groups, near

MIN_PIXELS = 40
CLOCK = re.compile(r"^\d+:\d\d(:\d\d)?$")


def colour_of(path):
    """The fill of a footprint's path or circle, as an RGB tuple."""
    fill = path.get("fill")
    return tuple(int(fill[i:i + 2], 16) for i in (1, 3, 5))


def footprint_box(element):
    if element.tag == SVG + "circle":
        cx, cy, r = (float(element.get(k)) for k in ("cx", "cy", "r"))
        return cx - r, cy - r, cx + r, cy + r
    numbers = [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", element.get("d"))]
    xs, ys = numbers[0::2], numbers[1::2]
    return min(xs), min(ys), max(xs), max(ys)


def check_map(rsvg, svg):
    problems = []
    root = ET.parse(svg).getroot()
    axis = groups(root, "axis")[0]
    texts = [t.text for t in axis.iter(SVG + "text")]
    if "x (km)" not in texts or "y (km)" not in texts:
        problems.append(f"the map's axes are not in km: {texts[-2:]}")
    ticks = [float(t) for t in texts if re.fullmatch(r"-?\d+(\.\d+)?", t)]
    if not ticks or max(abs(v) for v in ticks) >= 1000:
        problems.append(f"the map's tick labels are not short numbers of km: {ticks}")
    image = picture_layout.render(rsvg, svg)
    scale = image.width / float(root.get("width"))
    for g in groups(root, "robot"):
        name = g.find(SVG + "title").text
        shape = next(e for e in g if e.tag in (SVG + "path", SVG + "circle"))
        colour = colour_of(shape)
        x0, y0, x1, y1 = footprint_box(shape)
        seen = sum(1 for x in range(int(x0 * scale) - 1, int(x1 * scale) + 2)
                   for y in range(int(y0 * scale) - 1, int(y1 * scale) + 2)
                   if near(image.getpixel((x, y)), colour, 30))
        if seen < MIN_PIXELS:
            problems.append(f"robot {name} shows as {seen} pixels of its colour, expected {MIN_PIXELS} or more")
    return problems


def check_timeline(rsvg, svg, plan):
    problems = []
    root = ET.parse(svg).getroot()
    ticks = [t.text for t in groups(root, "axis")[0].iter(SVG + "text")]
    if not all(CLOCK.match(t) for t in ticks) or len(ticks) < 3:
        problems.append(f"the timeline's ticks are not times on a clock: {ticks}")
    makespan = [t.text for t in groups(root, "makespan")[0].iter(SVG + "text")]
    h, m, s = (int(v) for v in makespan[0].split()[-1].split(":"))
    if abs(h * 3600 + m * 60 + s - plan["schedule"]["makespan"]) > 0.5:
        problems.append(f"the makespan reads {makespan[0]!r}, plan.json has {plan['schedule']['makespan']} s")
    # Each event's time as people read it: seconds under an hour, a clock from one on; equal to plan.json's.
    times = sorted(e["time"] for e in plan["schedule"]["events"])
    titles = [g.find(SVG + "title").text for cls in ("handoff", "pickup", "dropoff") for g in groups(root, cls)]
    read = []
    for title in titles:
        when = title.rsplit(" at ", 1)[1]
        if CLOCK.match(when):
            h, m, s = (int(v) for v in when.split(":"))
            read.append(h * 3600 + m * 60 + s)
            if read[-1] < 3600:
                problems.append(f"an event under an hour on a clock: {title!r}")
        elif when.endswith(" s"):
            read.append(float(when[:-2]))
            if read[-1] >= 3600:
                problems.append(f"an event past an hour in seconds: {title!r}")
        else:
            problems.append(f"an event's time is neither seconds nor a clock: {title!r}")
    if len(read) != len(times) or any(abs(a - b) > 0.5 for a, b in zip(sorted(read), times)):
        problems.append(f"the events' times read {sorted(read)}, plan.json has {times}")
    if not any(t >= 3600 for t in read):
        problems.append("no event past an hour: the scenario should have some")
    problems += picture_layout.check_timeline(rsvg, svg, plan)
    return problems


def main():
    exe, rsvg, scenario, workdir = sys.argv[1:5]
    os.makedirs(workdir, exist_ok=True)
    run = subprocess.run([exe, "plan", scenario, "--out", workdir, "--svg"], capture_output=True, text=True)
    assert run.returncode == 0, f"itplan plan failed ({run.returncode}): {run.stderr}"
    plan = json.load(open(os.path.join(workdir, "plan.json")))
    assert plan["schedule"]["makespan"] >= 3600, "the scenario should take hours"
    problems = check_map(rsvg, os.path.join(workdir, "plan.svg"))
    problems += check_timeline(rsvg, os.path.join(workdir, "timeline.svg"), plan)
    assert not problems, "\n".join(problems)
    print("pictures at scale ok:", len(plan["schedule"]["robots"]), "robots, makespan", plan["schedule"]["makespan"])


if __name__ == "__main__":
    main()
