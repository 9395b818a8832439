#!/usr/bin/python3
"""The experiments of Section V of the Interaction Templates report, reproduced.

Runs `itplan bench --method both` (it: Interaction Templates, tmp: the
FFRob-style task-and-motion planner, seed by seed) on the river, field and lake examples
with the paper's trial counts (19, 20, 15), then draws the paper's figures 3
to 5: planning time and execution time, mean with standard-deviation bars,
IT beside the baseline, one pair per experiment, as SVG and PNG. Prints the
table of means and standard deviations (Markdown) and writes it to
OUT/table.md, with the machine it ran on.

Given scenario files instead, runs the same comparison on each (10 trials
unless --trials says otherwise): a table row pair and a figure per scenario.

Usage: bench/paper_experiments.py [SCENARIO...] [--itplan build/cli/itplan] [--out out] [--trials N] [--beyond]
                                  [--smoothing]

IT runs as the paper describes it, without the path smoothing itplan adds
(planner.smoothing: false in a copy of each scenario), since the baseline's
paths are not smoothed either; --smoothing keeps it.

Debian's python3 with python3-matplotlib (scripts/install-deps.sh installs it).
"""

import argparse
import csv
import os
import platform
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (figure, example, trials in the paper, the paper's title of the experiment)
EXPERIMENTS = [
    (3, "river", 19, "required cooperation (river)"),
    (4, "field", 20, "optional cooperation, homogeneous (open field)"),
    (5, "lake", 15, "optional cooperation, heterogeneous (lake)"),
]
# Beyond the paper (--beyond): two payloads at once, and an island; table rows only.
BEYOND = [
    (None, "harbour", 10, "two payloads at once (harbour)"),
    (None, "tutorial", 10, "an island in a lake (tutorial)"),
]
METHODS = [("it", "IT"), ("tmp", "FFRob-style TMP")]

# CSV column -> (table heading, format)
FIGURES = [
    ("preprocessing_s", "pre-processing (s)", "{:.4f}"),
    ("task_planning_s", "planning (s)", "{:.4f}"),
    ("schedule_s", "schedule (s)", "{:.4f}"),
    ("makespan", "execution (s)", "{:.2f}"),
    ("cost", "payload cost (s)", "{:.2f}"),
    ("motion_queries", "motion queries", "{:.1f}"),
    ("handoffs", "hand-offs", "{:.2f}"),
]


def without_smoothing(scenario, out, example):
    """A copy of the scenario with planner.smoothing false: IT as the paper has it (the baseline is never smoothed)."""
    lines = open(scenario).read().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("planner:"):
            rest = line[len("planner:"):].strip()
            if rest.startswith("{"):
                lines[i] = "planner: {smoothing: false, " + rest[1:].lstrip()
            else:
                lines.insert(i + 1, "  smoothing: false")
            break
    else:
        lines.append("planner: {smoothing: false}")
    path = os.path.join(out, f"{example}-unsmoothed.yaml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def run_bench(itplan, example, scenario, trials, out, smoothing=False):
    """Both methods seed by seed in one process, so that both see the same machine load."""
    if not smoothing:
        scenario = without_smoothing(scenario, out, example)
    path = os.path.join(out, f"{example}.csv")
    subprocess.run([itplan, "bench", scenario, "--trials", str(trials), "--method", "both", "--out", path],
                   check=True, stdout=subprocess.DEVNULL)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {method: [r for r in rows if r["method"] == method] for method, _ in METHODS}


def mean_sd(rows, column):
    values = [float(r[column]) for r in rows if r["solved"] == "1"]
    if not values:
        return float("nan"), float("nan")
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def machine():
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def table(results, experiments):
    head = "| experiment | method | trials solved | " + " | ".join(h for _, h, _ in FIGURES) + " |"
    lines = [head, "|" + "---|" * (3 + len(FIGURES))]
    for number, example, _, _ in experiments:
        for method, label in METHODS:
            rows = results[(example, method)]
            solved = sum(r["solved"] == "1" for r in rows)
            cells = []
            for column, _, fmt in FIGURES:
                m, s = mean_sd(rows, column)
                cells.append(f"{fmt.format(m)} ± {fmt.format(s)}")
            name = f"Fig. {number}: {example}" if number else example
            lines.append(f"| {name} | {label} | {solved}/{len(rows)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def draw(results, experiments, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # Same data, same file: no dates or random ids in the SVG.
    plt.rcParams["svg.hashsalt"] = "itplan"
    written = []
    colours = ["#1f6f8b", "#c8553d"]
    for number, example, _, title in experiments:
        fig, axes = plt.subplots(1, 2, figsize=(7.5, 3.2))
        panels = [("task_planning_s", "planning time", "a", 1000.0, "milliseconds"),
                  ("makespan", "execution time", "b", 1.0, "seconds")]
        for ax, (column, label, letter, scale, unit) in zip(axes, panels):
            means, sds = zip(*(mean_sd(results[(example, m)], column) for m, _ in METHODS))
            ax.bar([name for _, name in METHODS], [m * scale for m in means], yerr=[s * scale for s in sds],
                   capsize=6, color=colours)
            ax.set_ylabel(unit)
            ax.set_title(f"({letter}) {label}")
            ax.set_ylim(bottom=0)
        fig.suptitle(f"Fig. {number}: {title}" if number else title)
        fig.tight_layout()
        for ext in ("svg", "png"):
            path = os.path.join(out, f"fig{number}-{example}.{ext}" if number else f"{example}.{ext}")
            fig.savefig(path, dpi=110, metadata={"Date": None} if ext == "svg" else {"Software": None})
            written.append(path)
        plt.close(fig)
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*", metavar="SCENARIO",
                        help="scenario files to compare the methods on (default: the paper's three experiments)")
    parser.add_argument("--itplan", default=os.path.join(ROOT, "build", "cli", "itplan"), help="the itplan command (default: %(default)s)")
    parser.add_argument("--out", default="out", help="folder for CSVs, the table and figures (default: %(default)s)")
    parser.add_argument("--trials", type=int,
                        help="trials per experiment (default: the paper's counts, 19, 20 and 15; 10 for scenarios)")
    parser.add_argument("--beyond", action="store_true",
                        help="with the paper's experiments, also the harbour and tutorial examples (table only)")
    parser.add_argument("--smoothing", action="store_true",
                        help="smooth IT's paths (planner.smoothing); by default both methods run as the paper has them")
    args = parser.parse_args()
    if args.trials is not None and args.trials < 1:
        parser.error("--trials must be at least 1")
    if not os.access(args.itplan, os.X_OK):
        parser.error(f"{args.itplan}: no itplan command there; build first (scripts/build.sh build)")
    for scenario in args.scenarios:
        if not os.path.isfile(scenario):
            parser.error(f"{scenario}: no such scenario file")
    os.makedirs(args.out, exist_ok=True)

    if args.scenarios:
        experiments = [(None, os.path.splitext(os.path.basename(p))[0], 10, os.path.basename(p)) for p in args.scenarios]
        paths = dict(zip((e[1] for e in experiments), args.scenarios))
    else:
        experiments = EXPERIMENTS + (BEYOND if args.beyond else [])
        paths = {e[1]: os.path.join(ROOT, "examples", f"{e[1]}.yaml") for e in experiments}
    results = {}
    for number, example, trials, _ in experiments:
        n = args.trials or trials
        print(f"{example}: {n} trials of each method...", file=sys.stderr)
        for method, rows in run_bench(args.itplan, example, paths[example], n, args.out, args.smoothing).items():
            results[(example, method)] = rows

    text = table(results, experiments)
    report = f"{text}\n\nMachine: {machine()}.\n"
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(report)
    print(report)
    figured = [e for e in experiments if e[0] is not None or args.scenarios]
    for path in draw(results, figured, args.out):
        print("wrote", os.path.relpath(path))


if __name__ == "__main__":
    main()
