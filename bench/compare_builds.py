#!/usr/bin/python3
"""Two builds' benchmark programs timed against each other in one command:
each program of BEFORE and AFTER run alternately ROUNDS times, its best wall
time kept, and the ratio after/before printed (below 1: faster). For a
change that must not change speed, the ratios show noise or not; the
machine is shared, so alternate and keep the best.

Usage: bench/compare_builds.py BEFORE_DIR AFTER_DIR [--rounds N] -- "PROGRAM ARGS" ...
  e.g. bench/compare_builds.py /tmp/before build/bench --rounds 3 -- \\
         "itplan_bench_schedule examples" "itplan_bench_stages examples"
"""
import argparse
import math
import os
import shlex
import subprocess
import sys
import time


def wall_time(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("programs", nargs="+")
    args = parser.parse_args()
    ratios = []
    print(f"{'program':44} {'before s':>9} {'after s':>9} {'after/before':>12}")
    for program in args.programs:
        name, *rest = shlex.split(program)
        best = {"before": math.inf, "after": math.inf}
        for _ in range(args.rounds):
            for side in ("before", "after"):
                folder = getattr(args, side)
                best[side] = min(best[side], wall_time([os.path.join(folder, name), *rest]))
        ratio = best["after"] / best["before"]
        ratios.append(ratio)
        print(f"{program:44} {best['before']:9.2f} {best['after']:9.2f} {ratio:12.3f}")
    mean = math.exp(sum(math.log(r) for r in ratios) / len(ratios))
    print(f"geometric mean after/before over {len(ratios)} programs: {mean:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
