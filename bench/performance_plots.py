#!/usr/bin/python3
"""Runs the performance benchmarks and draws how their costs grow (SVG):

  perf-prm-vs-ompl.svg  roadmap construction time against samples, itplan and
                        OMPL's PRM, per world and robot (itplan_bench_vs_ompl,
                        when OMPL was found at build time)
  perf-stages.svg       each planning stage's time against samples, robots,
                        tasks and placements on the large world
                        (itplan_bench_stages)

and keeps the programs' output (*.txt) and data (*.csv) beside them.

Usage: performance_plots.py [--build DIR] [--out DIR] [--quick]
Needs Debian's python3-matplotlib (scripts/install-deps.sh installs it).
"""
import argparse
import csv
import os
import subprocess
import sys
from collections import defaultdict


def run(program, args, out, name):
    text = subprocess.run([program] + args, check=True, capture_output=True, text=True).stdout
    with open(os.path.join(out, name + ".txt"), "w") as f:
        f.write(text)
    return text


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, metadata={"Date": None})


def plot_vs_ompl(plt, data, path):
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True)
    styles = {"itplan": ("C0", "-", "itplan (k = 10, every edge checked)"),
              "itplan-2k": ("C0", "--", "itplan (k = 20: OMPL's edges a vertex)"),
              "itplan-2thr": ("C2", "-", "itplan, 2 threads"),
              "itplan-lazy": ("C0", ":", "itplan lazy (edges left for the search)"),
              "ompl": ("C3", "-", "OMPL PRM (k = 10)")}
    for i, world in enumerate(("open", "cluttered")):
        for j, robot in enumerate(("point", "box")):
            ax = axes[i][j]
            for planner, (colour, dash, label) in styles.items():
                points = sorted((int(r["samples"]), float(r["build_s"])) for r in data
                                if r["world"] == world and r["robot"] == robot and r["planner"] == planner)
                if points:
                    ax.plot([p[0] for p in points], [p[1] for p in points], color=colour, linestyle=dash,
                            marker="o", markersize=3, label=label)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_title(f"{world} world, {robot} robot")
            ax.grid(True, which="both", alpha=0.3)
            if i == 1:
                ax.set_xlabel("samples")
            if j == 0:
                ax.set_ylabel("roadmap construction (s)")
    axes[0][0].legend(fontsize=7)
    save(fig, path)
    plt.close(fig)


def plot_stages(plt, data, path):
    series = ["samples", "robots", "tasks", "placements"]
    stages = [("templates_s", "templates"), ("roadmaps_s", "roadmaps"), ("search_s", "search"),
              ("auction_s", "auction"), ("schedule_s", "schedule"), ("total_s", "total")]
    fig, axes = plt.subplots(1, len(series), figsize=(14, 3.8))
    for ax, what in zip(axes, series):
        picked = sorted((r for r in data if r["series"] == what), key=lambda r: int(r["size"]))
        if not picked:
            ax.set_visible(False)
            continue
        x = [int(r["size"]) for r in picked]
        for key, label in stages:
            ax.plot(x, [1e3 * float(r[key]) for r in picked], marker="o", markersize=3, label=label,
                    linewidth=2.2 if key == "total_s" else 1.2)
        ax.set_xscale("log", base=2 if what != "samples" else 10)
        ax.set_yscale("log")
        ax.set_xlabel(what)
        ax.set_title(f"large world: time against {what}", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("time (ms)")
    axes[0].legend(fontsize=7)
    save(fig, path)
    plt.close(fig)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(here, "..", "build"))
    parser.add_argument("--out", default="performance")
    parser.add_argument("--quick", action="store_true", help="small sizes only (a check that it all runs)")
    args = parser.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams["svg.hashsalt"] = "itplan"
    os.makedirs(args.out, exist_ok=True)
    quick = ["--quick"] if args.quick else []
    bench = os.path.join(args.build, "bench")

    stages_csv = os.path.join(args.out, "stages.csv")
    run(os.path.join(bench, "itplan_bench_stages"),
        [os.path.join(here, "..", "examples"), "--csv", stages_csv] + quick, args.out, "stages")
    plot_stages(plt, rows(stages_csv), os.path.join(args.out, "perf-stages.svg"))
    written = ["perf-stages.svg"]

    vs_ompl = os.path.join(bench, "itplan_bench_vs_ompl")
    if os.path.exists(vs_ompl):
        ompl_csv = os.path.join(args.out, "vs_ompl.csv")
        run(vs_ompl, ["--csv", ompl_csv] + quick, args.out, "vs_ompl")
        plot_vs_ompl(plt, rows(ompl_csv), os.path.join(args.out, "perf-prm-vs-ompl.svg"))
        written.append("perf-prm-vs-ompl.svg")
    else:
        print("itplan_bench_vs_ompl not built (OMPL missing): no comparison plot", file=sys.stderr)
    print("wrote " + ", ".join(os.path.join(args.out, w) for w in written))


if __name__ == "__main__":
    main()
