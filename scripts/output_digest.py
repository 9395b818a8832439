#!/usr/bin/python3
"""Digests of everything `itplan plan` writes for every example and seeds 1,
7, 42, 5, 13 and 100: plan.json (without the timing figures of `stats`), roadmap.graphml,
plan.svg, timeline.svg and plan.html (its embedded plan.json likewise), one
line each. Two builds that print the same lines write the same files byte
for byte, which is what a change that must not change behaviour shows.

Usage: scripts/output_digest.py ITPLAN [OUT.txt]
"""
import glob
import hashlib
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SEEDS = (1, 7, 42, 5, 13, 100)


def untimed(plan):
    plan["stats"] = {k: v for k, v in plan["stats"].items() if not k.endswith("_s")}
    return plan


def digest(data):
    return hashlib.sha256(data).hexdigest()[:16]


def main():
    exe = sys.argv[1]
    lines = []
    for scenario in sorted(glob.glob(os.path.join(ROOT, "examples", "*.yaml"))):
        name = os.path.basename(scenario)
        for seed in SEEDS:
            with tempfile.TemporaryDirectory() as out:
                run = subprocess.run([exe, "plan", scenario, "--seed", str(seed), "--out", out, "--graphml", "--svg",
                                      "--html", "-q"], capture_output=True, timeout=900)
                lines.append(f"{name} seed {seed}: exit {run.returncode}")
                for file in sorted(os.listdir(out)):
                    data = open(os.path.join(out, file), "rb").read()
                    if file == "plan.json":
                        data = json.dumps(untimed(json.loads(data)), sort_keys=True).encode()
                    elif file == "plan.html":
                        text = data.decode()
                        m = re.search(r'(<script id="plan" type="application/json">)(.*?)(</script>)', text, re.S)
                        plan = json.dumps(untimed(json.loads(m.group(2))), sort_keys=True)
                        data = (text[:m.start(2)] + plan + text[m.end(2):]).encode()
                    lines.append(f"  {file} {digest(data)}")
    text = "\n".join(lines) + "\n"
    if len(sys.argv) > 2:
        open(sys.argv[2], "w").write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
