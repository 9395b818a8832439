#!/usr/bin/python3
"""Runs itplan_bench_scale on two small fleets with both methods and checks
what it wrote: one CSV row per world and method, every payload scheduled,
IT's makespan never under the auction's estimate, the stages adding up to
no more than the total, peak memory measured; the figure as SVG with a bar
per row; the worlds as scenario files that `itplan bench --method both`
plans to the same makespans for the same seed.

Usage: check_scale.py BUILD_DIR OUT_DIR
"""
import csv
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

build, out = sys.argv[1:3]
shutil.rmtree(out, ignore_errors=True)
bench = os.path.join(build, "bench", "itplan_bench_scale")
run = subprocess.run([bench, "--sizes", "10x2,16x4", "--method", "both", "--out", out], capture_output=True,
                     text=True, timeout=600)
assert run.returncode == 0, run.stderr

problems = []
with open(os.path.join(out, "scale.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
names = [(r["world"], r["method"]) for r in rows]
expected = [(w, m) for w in ("fleet10x2", "fleet16x4") for m in ("it", "tmp")]
if names != expected:
    problems.append(f"scale.csv rows {names}, expected {expected}")
for r in rows:
    stages = sum(float(r[k]) for k in ("build_s", "search_s", "auction_s", "schedule_s"))
    if r["solved"] != r["payloads"] or r["unscheduled"] != "0":
        problems.append(f"not every payload scheduled: {r}")
    if not 0 < stages <= float(r["total_s"]) + 1e-3:
        problems.append(f"stages {stages} against total {r['total_s']}: {r}")
    if float(r["peak_mib"]) <= 0:
        problems.append(f"no peak memory: {r}")
    if r["method"] == "it" and float(r["makespan"]) < float(r["estimate"]) - 0.01:
        problems.append(f"makespan under the auction's estimate: {r}")
    if not float(r["bound"]) - 0.01 <= float(r["makespan"]) <= float(r["makespan_first_pass"]) + 0.01:
        problems.append(f"makespan not between its bound and the first pass's (the loop never makes it worse): {r}")
    if r["method"] == "tmp" and r["iterations"] != "0":
        problems.append(f"the baseline ran the improvement loop: {r}")

svg = ET.parse(os.path.join(out, "scale.svg")).getroot()
bars = [e for e in svg.iter() if e.tag.endswith("rect")]
if len(bars) < 2 * 5:  # per size: four stages of IT and the baseline, in two panels
    problems.append(f"scale.svg has {len(bars)} rects")

# The same world through the command line, same seed: the same makespans.
itplan = os.path.join(build, "cli", "itplan")
world = os.path.join(out, "worlds", "fleet16x4.yaml")
bench_csv = os.path.join(out, "bench.csv")
cli = subprocess.run([itplan, "bench", world, "--trials", "1", "--seed", "7", "--method", "both", "--out", bench_csv],
                     capture_output=True, text=True, timeout=600)
assert cli.returncode == 0, cli.stderr
with open(bench_csv, newline="") as f:
    trials = {t["method"]: t for t in csv.DictReader(f)}
for r in rows:
    if r["world"] != "fleet16x4":
        continue
    t = trials.get(r["method"])
    if t is None or abs(float(t["makespan"]) - float(r["makespan"])) > 0.01:
        problems.append(f"itplan bench {r['method']}: {t and t['makespan']}, itplan_bench_scale: {r['makespan']}")

if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"{len(rows)} rows, {len(bars)} bars, bench agrees")
