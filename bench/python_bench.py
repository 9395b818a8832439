#!/usr/bin/python3
"""What Python costs: (1) `itplan.plan` called from Python against the same
work measured inside the library (plan.json's stats: pre-processing and
planning) on the river and on a 20,000-sample river, and (2) a sweep of
itplan.sweep on a local Dask cluster against `itplan bench` run serially on
the same trials. Ratios of runs on the same machine, in one command.

Usage: PYTHONPATH=build/python bench/python_bench.py [--itplan build/cli/itplan] [--trials 100]
"""
import argparse
import os
import subprocess
import tempfile
import time

import itplan
import itplan.sweep

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def call_cost(text, name, repeats):
    scenario = itplan.Scenario.from_yaml(text, name=name)
    walls, inner = [], []
    for i in range(repeats):
        start = time.perf_counter()
        plan = itplan.plan(scenario, seed=7 + i)
        walls.append(time.perf_counter() - start)
        st = plan.to_dict()["stats"]
        inner.append(st["preprocessing_s"] + st["planning_s"])
    wall, work = sum(walls) / repeats, sum(inner) / repeats
    print(f"case python_call_{name}: {wall * 1000:.2f} ms through Python, {work * 1000:.2f} ms of library work, "
          f"ratio {wall / work:.3f} (overhead {(wall - work) * 1000:.2f} ms a call)")


def threads(text):
    """Two plans one after the other, then the same two on two threads at once."""
    import threading

    scenario = itplan.Scenario.from_yaml(text, name="river-dense")
    start = time.perf_counter()
    for seed in (1, 2):
        itplan.plan(scenario, seed=seed)
    serial = time.perf_counter() - start
    start = time.perf_counter()
    workers = [threading.Thread(target=itplan.plan, args=(scenario,), kwargs={"seed": seed}) for seed in (1, 2)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    parallel = time.perf_counter() - start
    print(f"case python_threads: two plans on two threads {parallel:.3f} s, one after the other {serial:.3f} s, "
          f"ratio {parallel / serial:.2f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--itplan", default=os.path.join(ROOT, "build", "cli", "itplan"),
                        help="the itplan command (default: %(default)s)")
    parser.add_argument("--trials", type=int, default=100, help="trials of the sweep (default: %(default)s)")
    args = parser.parse_args()
    river = open(os.path.join(ROOT, "examples", "river.yaml")).read()
    call_cost(river, "river", 20)
    call_cost(river.replace("samples: 400", "samples: 20000"), "river20k", 3)
    threads(river.replace("samples: 400", "samples: 5000"))

    path = os.path.join(ROOT, "examples", "river.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        subprocess.run([args.itplan, "bench", path, "--trials", str(args.trials), "--seed", "1", "--out",
                        os.path.join(tmp, "bench.csv")], check=True, capture_output=True)
        serial = time.perf_counter() - start
    start = time.perf_counter()
    rows = itplan.sweep.run([path], args.trials, seed=1)
    swept = time.perf_counter() - start
    assert len(rows) == args.trials
    print(f"case sweep_{args.trials}: local cluster of {os.cpu_count()} workers {swept:.2f} s (cluster start "
          f"included), itplan bench serially {serial:.2f} s, ratio {swept / serial:.2f}")


if __name__ == "__main__":
    main()
