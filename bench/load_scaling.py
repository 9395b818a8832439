#!/usr/bin/python3
"""How loading a scenario grows with its size: writes scenarios of several
kinds (many small obstacles, many robots, many tasks, one long shoreline) at
growing sizes, runs `itplan validate` on each in a child process, and reports
seconds and peak memory per MiB of file. Linear loading shows as per-MiB
figures that stay flat from the smallest size to the largest (the last column:
the largest size's cost per MiB over the smallest's).

Usage: load_scaling.py ITPLAN [--sizes-kib 256,1024,2048,4000] [--out out/load-scaling.csv]
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile
import time

KINDS = ("obstacles", "robots", "tasks", "shoreline")

HEAD = ["version: 1", "world:", "  bounds: [0, 0, 10000, 10000]", "  default_terrain: land"]
TYPES = ["agent_types:", "  truck: {terrain: [land], footprint: {circle: 0.2}, speed: 1}"]


def filled(make_line, target_bytes):
    """Lines make_line(0), make_line(1), ... until they hold target_bytes."""
    lines, size = [], 0
    while size < target_bytes:
        lines.append(make_line(len(lines)))
        size += len(lines[-1]) + 1
    return lines


def scenario(kind, target_bytes):
    """A valid scenario of about `target_bytes` whose bulk is `kind`."""
    lines = list(HEAD)
    if kind == "obstacles":
        def obstacle(i):
            x, y = 10 + 3 * (i % 3000), 10 + 3 * (i // 3000)
            return f"    - polygon: [[{x}, {y}], [{x + 1}, {y}], [{x + 1}, {y + 1}]]"
        lines += ["  obstacles:"] + filled(obstacle, target_bytes)
    if kind == "shoreline":
        n = min(100_000, max(8, target_bytes // 24))  # the loader's limit for one polygon
        points = ", ".join(f"[{5000 + 4000 * math.cos(2 * math.pi * k / n):.4f}, "
                           f"{5000 + 4000 * math.sin(2 * math.pi * k / n):.4f}]" for k in range(n))
        lines += ["  terrain:", "    - kind: water", f"      polygon: [{points}]"]
    lines += TYPES + ["robots:"]
    if kind == "robots":
        lines += filled(lambda i: f"  - {{name: r{i}, type: truck, start: [{5 + (i % 9000)}.5, {5 + (i // 9000)}, 0]}}",
                        target_bytes)
    else:
        lines.append("  - {name: r0, type: truck, start: [9995, 9995, 0]}")
    lines.append("tasks:")
    if kind == "tasks":
        lines += filled(lambda i: f"  - {{name: t{i}, start: [{5 + (i % 9000)}.1, 20], goal: [30, {40 + i // 9000}]}}",
                        target_bytes)
    else:
        lines.append("  - {name: t0, start: [9990, 9990], goal: [9980, 9990]}")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    parser.add_argument("itplan", help="the itplan program")
    parser.add_argument("--sizes-kib", default="256,1024,2048,4000", help="file sizes to write, in KiB")
    parser.add_argument("--kinds", default=",".join(KINDS), help="what fills the files")
    parser.add_argument("--out", default="out/load-scaling.csv", help="CSV to write")
    args = parser.parse_args()
    sizes = [int(s) * 1024 for s in args.sizes_kib.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for kind in args.kinds.split(","):
            for size in sizes:
                path = os.path.join(tmp, f"{kind}-{size}.yaml")
                with open(path, "w") as f:
                    f.write(scenario(kind, size))
                mib = os.path.getsize(path) / 2**20
                seconds, peak, status, err = measure_alone(args.itplan, path)
                if status != 0:
                    sys.exit(f"{path}: itplan validate exited {status}: {err}")
                rows.append({"kind": kind, "mib": f"{mib:.3f}", "seconds": f"{seconds:.3f}", "peak_mib": f"{peak:.1f}",
                             "s_per_mib": f"{seconds / mib:.3f}", "peak_mib_per_mib": f"{peak / mib:.1f}"})
                print(f"{kind:10s} {mib:8.2f} MiB  {seconds:8.2f} s  {peak:8.1f} MiB peak", flush=True)
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print("\nper MiB, largest file over smallest (1.0 is linear):")
    for kind in args.kinds.split(","):
        mine = [r for r in rows if r["kind"] == kind]
        t = float(mine[-1]["s_per_mib"]) / max(float(mine[0]["s_per_mib"]), 1e-9)
        m = float(mine[-1]["peak_mib_per_mib"]) / max(float(mine[0]["peak_mib_per_mib"]), 1e-9)
        print(f"case load_{kind}: time per MiB ratio {t:.2f}, memory per MiB ratio {m:.2f}")
    print(f"wrote {args.out}")


def measure_alone(itplan, path):
    """(seconds, peak MiB, exit status, stderr) of `itplan validate path`, in a
    child process of its own so that wait4's peak memory is that run's alone."""
    start = time.monotonic()
    child = subprocess.Popen([itplan, "validate", path, "-q"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             text=True)
    _, status, usage = os.wait4(child.pid, 0)
    seconds = time.monotonic() - start
    err = child.stderr.read()
    child.stderr.close()
    return seconds, usage.ru_maxrss / 1024.0, os.waitstatus_to_exitcode(status), err


if __name__ == "__main__":
    main()
