#!/usr/bin/env python3
"""Checks itplan's pictures with outside readers: Python's XML parser reads
the SVG files, librsvg (rsvg-convert) renders them, and what they hold is
counted: one hand-off marker per hand-off in plan.json, one glyph per
placement, one footprint per robot, a legend and a scale bar; the timeline's
hand-offs and makespan; PNG files are PNG. Also `itplan render` with a plan
and `itplan validate --render` on a scenario with a problem.

Usage: check_pictures.py ITPLAN RSVG_CONVERT SCENARIO WORKDIR
"""
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import picture_layout

SVG = "{http://www.w3.org/2000/svg}"


def groups(path, cls):
    root = ET.parse(path).getroot()
    assert root.tag == SVG + "svg", f"{path}: not an SVG document"
    return [g for g in root.iter(SVG + "g") if g.get("class") == cls]


def rendered(rsvg, svg, workdir):
    png = os.path.join(workdir, os.path.basename(svg) + ".rsvg.png")
    run = subprocess.run([rsvg, svg, "-o", png], capture_output=True, text=True)
    assert run.returncode == 0, f"rsvg-convert failed on {svg}: {run.stderr}"
    assert is_png(png) and os.path.getsize(png) > 1000, f"rsvg-convert made no picture of {svg}"


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n"


def text_with_second_task(text):
    """The scenario with a copy of its first task 2 m to the side, or None."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.strip().startswith("- {name:") and "goal:" in line and i > 0 and any(
                l.startswith("tasks:") for l in lines[:i]):
            name = line.split("name:")[1].split(",")[0].strip()
            copy = line.replace(f"name: {name}", f"name: {name}-again")
            return "\n".join(lines[:i + 1] + [copy] + lines[i + 1:]) + "\n"
    return None


def itplan(*args):
    return subprocess.run(list(args), capture_output=True, text=True)


def main():
    exe, rsvg, scenario, workdir = sys.argv[1:5]
    os.makedirs(workdir, exist_ok=True)
    run = itplan(exe, "plan", scenario, "--out", workdir, "--svg", "--png")
    assert run.returncode == 0, f"itplan plan failed ({run.returncode}): {run.stderr}"
    plan = json.load(open(f"{workdir}/plan.json"))
    handoffs = sum(1 for t in plan["tasks"] for s in t["subtasks"] if s["handoff"] is not None)
    subtasks = sum(len(t["subtasks"]) for t in plan["tasks"])
    svg = f"{workdir}/plan.svg"

    assert len(groups(svg, "handoff")) == handoffs, f"{len(groups(svg, 'handoff'))} hand-off markers, {handoffs} hand-offs"
    assert len(groups(svg, "placement")) == len(plan["placements"]), "one glyph per placement"
    assert len(groups(svg, "flow")) == subtasks, "one flow line per subtask"
    assert len(groups(svg, "robot")) == len(plan["schedule"]["robots"]), "one footprint per robot"
    assert len(groups(svg, "legend")) == 1 and len(groups(svg, "scale-bar")) == 1, "a legend and a scale bar"
    assert groups(svg, "roadmap"), "roadmaps drawn unless hidden"
    assert any(g.find(SVG + "title").text == "water" for g in groups(svg, "terrain") if g.find(SVG + "title") is not None)
    rendered(rsvg, svg, workdir)

    timeline = f"{workdir}/timeline.svg"
    events = plan["schedule"]["events"]
    assert len(groups(timeline, "handoff")) == sum(1 for e in events if e["event"] == "handoff")
    assert len(groups(timeline, "pickup")) == sum(1 for e in events if e["event"] == "pickup")
    assert len(groups(timeline, "dropoff")) == sum(1 for e in events if e["event"] == "dropoff")
    assert len(groups(timeline, "makespan")) == 1
    assert len(groups(timeline, "robot-row")) == len(plan["schedule"]["robots"])
    rendered(rsvg, timeline, workdir)
    assert is_png(f"{workdir}/plan.png"), "plan.png is a PNG"
    assert is_png(f"{workdir}/timeline.png"), "--png also writes timeline.png"
    problems = picture_layout.check_map(rsvg, svg, len(plan["tasks"]))
    problems += picture_layout.check_timeline(rsvg, timeline, plan)
    assert not problems, "\n".join(problems)

    # Two payloads through the same docks: four markers at two places, all readable.
    shared = os.path.join(workdir, "shared")
    twice = text_with_second_task(open(scenario).read())
    if twice:
        shared_file = os.path.join(workdir, "shared.yaml")
        open(shared_file, "w").write(twice)
        run = itplan(exe, "plan", shared_file, "--out", shared, "--svg")
        assert run.returncode == 0, run.stderr
        shared_plan = json.load(open(f"{shared}/plan.json"))
        problems = picture_layout.check_map(rsvg, f"{shared}/plan.svg", len(shared_plan["tasks"]))
        problems += picture_layout.check_timeline(rsvg, f"{shared}/timeline.svg", shared_plan)
        assert not problems, "\n".join(problems)

    # Without roadmaps.
    hidden = os.path.join(workdir, "hidden")
    run = itplan(exe, "plan", scenario, "--out", hidden, "--svg", "--no-roadmap")
    assert run.returncode == 0 and not groups(f"{hidden}/plan.svg", "roadmap"), "--no-roadmap hides the roadmaps"

    # render: the scenario alone, and with the plan.
    alone = os.path.join(workdir, "alone.svg")
    run = itplan(exe, "render", scenario, "--out", alone)
    assert run.returncode == 0, run.stderr
    assert not groups(alone, "flow") and len(groups(alone, "placement")) == len(plan["placements"])
    rendered(rsvg, alone, workdir)
    with_plan = os.path.join(workdir, "with-plan.png")
    run = itplan(exe, "render", scenario, "--plan", f"{workdir}/plan.json", "--out", with_plan)
    assert run.returncode == 0 and is_png(with_plan), run.stderr
    with_plan_svg = os.path.join(workdir, "with-plan.svg")
    itplan(exe, "render", scenario, "--plan", f"{workdir}/plan.json", "--out", with_plan_svg)
    assert len(groups(with_plan_svg, "handoff")) == handoffs

    # validate --render: a robot standing in an obstacle is marked in red.
    text = open(scenario).read()
    first_robot = next(line for line in text.splitlines() if "start:" in line and "name:" in line)
    broken = text.replace(first_robot, first_robot.split("start:")[0] + "start: [-5, -5, 0]}")
    broken_file = os.path.join(workdir, "broken.yaml")
    open(broken_file, "w").write(broken)
    marked = os.path.join(workdir, "problems.svg")
    run = itplan(exe, "validate", broken_file, "--render", marked)
    assert run.returncode == 2, f"validate should fail: {run.stdout}"
    problems = groups(marked, "problem")
    assert len(problems) >= 1, "the problem is marked"
    assert "outside" in problems[0].find(SVG + "title").text or "bounds" in problems[0].find(SVG + "title").text, \
        problems[0].find(SVG + "title").text
    rendered(rsvg, marked, workdir)
    print("pictures ok:", handoffs, "hand-offs,", len(plan["placements"]), "placements")


if __name__ == "__main__":
    main()
