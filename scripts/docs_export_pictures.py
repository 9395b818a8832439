#!/usr/bin/env python3
"""The README's export pictures, from the East River plan exported by
itplan: its GeoJSON drawn by geopandas over the NYC borough map it was
imported from, and a still of its MCAP bag as decoded by the MCAP
reference reader (scripts/mcap_still.cjs), drawn as a player's top view.

Usage: scripts/docs_export_pictures.py ITPLAN OUT_DIR   (scripts/npm-readers.sh first)
"""
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import geopandas  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NYBB = "/usr/lib/python3/dist-packages/geopandas/datasets/nybb_16a.zip"
TYPES = {"truck": "#d95f02", "ferry": "#1d3f8f"}
STILL_AT = 300.0


def main():
    exe, out = sys.argv[1:3]
    work = tempfile.mkdtemp(prefix="itplan-docs-export-")
    scenario = os.path.join(ROOT, "examples", "east-river.yaml")
    subprocess.run([exe, "plan", scenario, "--out", work, "--export", f"{work}/plan.geojson", "--export",
                    f"{work}/plan.mcap"], check=True, capture_output=True)
    plan = geopandas.read_file(f"{work}/plan.geojson")
    boroughs = geopandas.read_file(f"zip://{NYBB}").to_crs(plan.crs)
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.set_facecolor("#9ecae1")
    boroughs.plot(ax=ax, color="#f1e9d2", edgecolor="#888888", linewidth=0.5)
    subtasks = plan[plan["kind"] == "subtask"]
    for agent_type, group in subtasks.groupby("agent_type"):
        group.plot(ax=ax, color=TYPES.get(agent_type, "#444444"), linewidth=2.5, label=f"{agent_type} legs")
    handoffs = plan[plan["kind"] == "handoff"]
    handoffs.plot(ax=ax, color="#ffb000", edgecolor="#222222", markersize=60, zorder=5, label="hand-offs")
    x0, y0, x1, y1 = subtasks.total_bounds
    pad = 600
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad, y1 + pad)
    ax.set_title("East River plan (GeoJSON) on the NYC borough map, EPSG:32618", fontsize=10)
    ax.legend(loc="lower right", fontsize=8)
    ax.ticklabel_format(style="plain", useOffset=False)
    ax.tick_params(labelsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "east-river-geojson.png"), dpi=110)
    plt.close(fig)

    modules = os.path.join(ROOT, "tests", "export", "npm", "node_modules")
    run = subprocess.run(["node", os.path.join(ROOT, "scripts", "mcap_still.cjs"), modules, f"{work}/plan.mcap",
                          str(STILL_AT)], check=True, capture_output=True, text=True)
    still = json.loads(run.stdout)
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.set_facecolor("#1e1e24")
    for marker in still["world"]:
        if marker["points"]:
            xs, ys = zip(*marker["points"])
            ax.plot(xs, ys, color="#5aa0e6" if marker["ns"] == "terrain" else "#bbbbbb", linewidth=0.8)
        elif marker["ns"] == "placements":
            x, y, _ = marker["pose"]
            ax.plot(x, y, "^", color="#ffb000", markersize=7)
    for robot, points in still["paths"].items():
        xs, ys = zip(*points)
        ax.plot(xs, ys, color="#8fd18f", linewidth=1, alpha=0.8)
    for robot, (x, y, _) in still["poses"].items():
        ax.plot(x, y, "o", color="#ffffff", markersize=6)
        ax.annotate(robot, (x, y), textcoords="offset points", xytext=(5, 5), color="#ffffff", fontsize=7)
    for payload in still["payloads"]:
        ax.plot(*payload["at"], "o", color=payload["color"], markersize=10, markeredgecolor="#ffffff")
    ax.set_aspect("equal")
    ax.set_title(f"plan.mcap at t = {STILL_AT:.0f} s: /world, /<robot>/plan, /<robot>/pose, /payloads", fontsize=9)
    ax.tick_params(labelsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "east-river-mcap.png"), dpi=110)
    plt.close(fig)
    print("wrote", os.path.join(out, "east-river-geojson.png"), os.path.join(out, "east-river-mcap.png"))


if __name__ == "__main__":
    main()
