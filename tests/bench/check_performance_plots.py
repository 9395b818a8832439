#!/usr/bin/python3
"""Runs bench/performance_plots.py --quick and checks what it wrote: the
stages CSV with every stage of the three examples and of each growth series,
solved, stage times adding up to no more than the total; the OMPL comparison
(when built) with every planner for every world, robot and size, itplan's
eager and OMPL's roadmaps holding every sample; both figures as SVG.

Usage: check_performance_plots.py BUILD_DIR SOURCE_DIR OUT_DIR
"""
import csv
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

build, source, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
script = os.path.join(source, "bench", "performance_plots.py")
run = subprocess.run([sys.executable, script, "--build", build, "--out", out, "--quick"], capture_output=True, text=True)
assert run.returncode == 0, run.stderr

problems = []
with open(os.path.join(out, "stages.csv"), newline="") as f:
    stages = list(csv.DictReader(f))
names = [(r["series"], r["world"], r["size"]) for r in stages]
expected = [("example", w, s) for w, s in (("river", "400"), ("field", "400"), ("lake", "500"))] + [
    ("samples", "large", "1000"), ("samples", "large", "4000"), ("robots", "large", "4"), ("robots", "large", "8")]
if names != expected:
    problems.append(f"stages.csv rows {names}, expected {expected}")
for r in stages:
    parts = sum(float(r[k]) for k in ("templates_s", "roadmaps_s", "search_s", "auction_s", "schedule_s"))
    if r["status"] != "solved" or not 0 < parts <= float(r["total_s"]):
        problems.append(f"stages.csv: {r}")

figures = ["perf-stages.svg"]
if os.path.exists(os.path.join(build, "bench", "itplan_bench_vs_ompl")):
    figures.append("perf-prm-vs-ompl.svg")
    with open(os.path.join(out, "vs_ompl.csv"), newline="") as f:
        ompl = list(csv.DictReader(f))
    keys = {(r["world"], r["robot"], r["samples"], r["planner"]) for r in ompl}
    for world in ("open", "cluttered"):
        for robot in ("point", "box"):
            for n in ("1000", "4000"):
                for planner in ("itplan", "itplan-2k", "itplan-2thr", "itplan-lazy", "ompl"):
                    if (world, robot, n, planner) not in keys:
                        problems.append(f"vs_ompl.csv lacks {world} {robot} {n} {planner}")
    for r in ompl:
        if r["planner"] != "itplan-lazy" and int(r["vertices"]) < int(r["samples"]):
            problems.append(f"vs_ompl.csv: a roadmap short of its samples: {r}")
    text = open(os.path.join(out, "vs_ompl.txt")).read()
    if text.count("itplan/ompl time ratio") != 2 * 2 * 2 * 3:
        problems.append("vs_ompl.txt: not one case line per world, robot, size and kind")
for name in figures:
    root = ET.parse(os.path.join(out, name)).getroot()
    if not root.tag.endswith("svg") or len(list(root.iter())) < 50:
        problems.append(f"{name}: not a drawn SVG")

if problems:
    print("\n".join(problems))
    sys.exit(1)
print("performance plots: ok")
