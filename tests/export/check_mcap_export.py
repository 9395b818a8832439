#!/usr/bin/env python3
"""The MCAP export read by readers nobody here wrote: plans SCENARIO with
`itplan plan --export plan.mcap` and exports plan.json again at another
`--rate` with `itplan export`, then has check_mcap.cjs (the MCAP reference
reader and Foxglove's ROS 2 CDR deserialiser, run by Node.js) decode every
message and compare it with plan.json. Exits 77 (skipped) when Node.js or
the readers are missing (scripts/npm-readers.sh installs them).

Usage: check_mcap_export.py ITPLAN SCENARIO WORKDIR NODE_MODULES
"""
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def check(node, modules, plan, mcap, rate):
    run = subprocess.run([node, os.path.join(HERE, "check_mcap.cjs"), modules, plan, mcap, str(rate)],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, f"{mcap}: {run.stderr}"
    print(mcap, run.stdout.strip())


def main():
    exe, scenario, workdir, modules = sys.argv[1:5]
    node = shutil.which("node")
    if not node or not os.path.isdir(os.path.join(modules, "@mcap", "core")):
        print("skipped: Node.js or the MCAP readers are missing (scripts/npm-readers.sh)")
        return 77
    os.makedirs(workdir, exist_ok=True)
    bag = os.path.join(workdir, "plan.mcap")
    run = subprocess.run([exe, "plan", scenario, "--out", workdir, "--export", bag], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    plan = os.path.join(workdir, "plan.json")
    check(node, modules, plan, bag, 10)
    again = os.path.join(workdir, "again.mcap")
    run = subprocess.run([exe, "export", plan, "--scenario", scenario, "--out", again, "--rate", "2.5"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    check(node, modules, plan, again, 2.5)
    # The same plan and rate give the same bag, byte for byte.
    run = subprocess.run([exe, "export", plan, "--scenario", scenario, "--out", again, "--format", "mcap"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert open(again, "rb").read() == open(bag, "rb").read(), "two exports of one plan differ"
    return 0


if __name__ == "__main__":
    sys.exit(main())
