"""Experiment sweeps (scenarios x seeds x methods) as Dask distributed tasks.

    python3 -m itplan.sweep SCENARIO... --trials N [--seed S] [--method it|tmp|both]
                            [--scheduler tcp://HOST:8786] --out FILE.csv

Each trial is one task: it plans the scenario with its seed and method and
returns the row `itplan bench` writes for it, with `scenario` first; the same
values for the same seeds apart from the timing columns. Without
--scheduler, a local cluster of this machine's cores (one process each) runs
them; with it, a running scheduler and its workers (start `dask-scheduler` on
one machine, `dask-worker tcp://HOST:8786` on the others). A worker that dies
loses no row: Dask runs its tasks again elsewhere.
"""
import argparse
import csv
import os
import sys

COLUMNS = ["scenario", "seed", "method", "solved", "preprocessing_s", "planning_s", "makespan", "cost",
           "motion_queries", "handoffs", "task_planning_s", "schedule_s", "graph_searches", "edge_checks", "status"]
TIMINGS = {"preprocessing_s", "planning_s", "task_planning_s", "schedule_s"}


def trial(name, text, seed, method):
    """One trial, as `itplan bench` runs it: the row for `seed` and `method`.
    Takes the scenario's text, so that workers on other machines need no file."""
    import itplan

    scenario = itplan.Scenario.from_yaml(text, name=name)
    row = {"scenario": name, "seed": str(seed), "method": method}
    try:
        plan = itplan.plan(scenario, seed=seed, method=method).to_dict()
    except ValueError as e:  # an automatic placement that fits nowhere
        if isinstance(e, itplan.InputError):
            raise
        return dict(row, solved="0", preprocessing_s="0.000000", planning_s="0.000000", makespan="", cost="",
                    motion_queries="0", handoffs="0", task_planning_s="0.000000", schedule_s="0.000000",
                    graph_searches="0", edge_checks="0", status="infeasible")
    st = plan["stats"]
    solved = plan["status"] == "solved"
    task_planning = st["search_s"] + st["auction_s"] + st.get("smoothing_s", 0.0)
    handoffs = sum(s["handoff"] is not None for t in plan["tasks"] for s in t["subtasks"])
    cost = sum(t["cost"] or 0.0 for t in plan["tasks"])
    return dict(row, solved="1" if solved else "0",
                preprocessing_s=f"{st['templates_s'] + st['roadmaps_s']:.6f}",
                planning_s=f"{task_planning + st['schedule_s']:.6f}",
                makespan=f"{plan['schedule']['makespan']:.6f}" if solved else "",
                cost=f"{cost:.6f}" if solved else "", motion_queries=str(st["motion_queries"]),
                handoffs=str(handoffs), task_planning_s=f"{task_planning:.6f}", schedule_s=f"{st['schedule_s']:.6f}",
                graph_searches=str(st["lazy_searches"]), edge_checks=str(st["edge_checks"]), status=plan["status"])


def _methods(method):
    if method == "both":
        return ["it", "tmp"]
    if method not in ("it", "tmp"):
        raise ValueError(f"method must be it, tmp or both, not {method!r}")
    return [method]


def run(scenarios, trials, seed=1, method="it", client=None, progress=None):
    """Every trial of every scenario (paths) on Dask: rows as dicts, in the
    order `itplan bench` writes them (scenario by scenario, seed by seed, it
    before tmp). `client` is a distributed.Client; None: a local cluster."""
    import distributed

    if trials < 1:
        raise ValueError("trials must be at least 1")
    jobs = []
    for path in scenarios:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for i in range(trials):
            for m in _methods(method):
                jobs.append((path, text, seed + i, m))
    own = client is None
    cluster = None
    if own:
        cluster = distributed.LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True,
                                           dashboard_address=None)
        client = distributed.Client(cluster)
    try:
        # Not pure: two equal trials are two runs (their timings differ); a
        # task whose worker dies is run again, up to three times.
        futures = [client.submit(trial, *job, pure=False, retries=3) for job in jobs]
        done = 0
        for _ in distributed.as_completed(futures):
            done += 1
            if progress:
                progress(done, len(futures))
        return client.gather(futures)
    finally:
        if own:
            client.close()
            cluster.close()


def write_csv(rows, path):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    partial = path + ".partial"
    with open(partial, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    os.replace(partial, path)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m itplan.sweep", description=__doc__.split("\n\n")[0])
    parser.add_argument("scenarios", nargs="+", metavar="SCENARIO")
    parser.add_argument("--trials", type=int, required=True, help="trials per scenario and method")
    parser.add_argument("--seed", type=int, default=1, help="the first trial's seed; the next count up (default: 1)")
    parser.add_argument("--method", default="it", choices=["it", "tmp", "both"], help="(default: it)")
    parser.add_argument("--scheduler", help="a running Dask scheduler, tcp://HOST:8786 (default: a local cluster)")
    parser.add_argument("--out", required=True, help="the CSV to write")
    args = parser.parse_args(argv)
    if args.trials < 1:
        parser.error("--trials must be at least 1")
    if args.seed < 0:
        parser.error("--seed must be 0 or more")
    for path in args.scenarios:
        if not os.path.isfile(path):
            parser.error(f"{path}: no such scenario file")
    progress = None
    if sys.stderr.isatty():
        def progress(done, total):
            print(f"\ritplan sweep: {done}/{total} trials", end="", file=sys.stderr, flush=True)
    client = None
    if args.scheduler:
        import distributed

        client = distributed.Client(args.scheduler, timeout="30s")
    try:
        rows = run(args.scenarios, args.trials, args.seed, args.method, client, progress)
    finally:
        if client is not None:
            client.close()
    if progress:
        print(file=sys.stderr)
    write_csv(rows, args.out)
    print(f"wrote {args.out}: {len(rows)} rows")
    return 0


if __name__ == "__main__":
    sys.exit(main())
