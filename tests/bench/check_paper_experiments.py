#!/usr/bin/python3
"""Runs bench/paper_experiments.py with a few trials and checks what it wrote:
one CSV per experiment with a row per trial and method, the table with a row
per experiment and method, and figures 3 to 5 as SVG (read by Python's XML
parser) and PNG (by signature and size).

Usage: check_paper_experiments.py ITPLAN SOURCE_DIR OUT_DIR
"""
import csv
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

itplan, source, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
script = os.path.join(source, "bench", "paper_experiments.py")
run = subprocess.run([sys.executable, script, "--itplan", itplan, "--out", out, "--trials", "2"],
                     capture_output=True, text=True)
assert run.returncode == 0, run.stderr

problems = []
for example in ("river", "field", "lake"):
    with open(os.path.join(out, f"{example}.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    # Seed by seed, IT then the baseline.
    expected = [(seed, method) for seed in ("7", "8") for method in ("it", "tmp")]
    if [(r["seed"], r["method"]) for r in rows] != expected:
        problems.append(f"{example}.csv: rows {[(r['seed'], r['method']) for r in rows]}, expected {expected}")
    if any(r["solved"] != "1" for r in rows):
        problems.append(f"{example}.csv: a trial not solved")
    if example == "river" and any(int(r["motion_queries"]) <= 1 for r in rows if r["method"] == "tmp"):
        problems.append("river: the baseline asked a single motion query")

table = open(os.path.join(out, "table.md")).read()
rows = [l for l in table.splitlines() if l.startswith("| Fig.")]
if len(rows) != 6:
    problems.append(f"table.md: {len(rows)} experiment rows, expected 6")
if "Machine:" not in table or table not in run.stdout:
    problems.append("the table is not printed, or says nothing of the machine")

for number, example in ((3, "river"), (4, "field"), (5, "lake")):
    svg = os.path.join(out, f"fig{number}-{example}.svg")
    root = ET.parse(svg).getroot()
    if not root.tag.endswith("svg"):
        problems.append(f"{svg}: not an SVG")
    text = open(svg).read()
    for words in ("planning time", "execution time", f"Fig. {number}"):
        if words not in text:
            problems.append(f"{svg}: no '{words}'")
    png = os.path.join(out, f"fig{number}-{example}.png")
    with open(png, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or int.from_bytes(head[16:20], "big") < 400:
        problems.append(f"{png}: not a PNG of a figure")

# Any scenario: a row pair and a figure named after the file; defaults in --help.
other = os.path.join(out, "any")
run = subprocess.run([sys.executable, script, os.path.join(source, "examples", "harbour.yaml"), "--itplan", itplan,
                      "--out", other, "--trials", "1"], capture_output=True, text=True)
if run.returncode != 0:
    problems.append(f"paper_experiments.py on a scenario failed: {run.stderr}")
else:
    table = open(os.path.join(other, "table.md")).read()
    if sum(l.startswith("| harbour |") for l in table.splitlines()) != 2:
        problems.append(f"the scenario's table has no IT and baseline rows:\n{table}")
    if not os.path.exists(os.path.join(other, "harbour.svg")):
        problems.append("no figure for the scenario")
help_text = subprocess.run([sys.executable, script, "--help"], capture_output=True, text=True).stdout
if "(default: out)" not in help_text or "SCENARIO" not in help_text:
    problems.append(f"--help shows no defaults or scenarios:\n{help_text}")

if problems:
    print("\n".join(problems))
    sys.exit(1)
print("paper experiments: 3 CSVs, the table and 3 figures as SVG and PNG")
