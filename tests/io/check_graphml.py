#!/usr/bin/env python3
"""Reads itplan's roadmap.graphml with networkx, an outside reader, and checks
it against plan.json: for every solved task, the shortest weight path from its
task_start node to its task_goal node equals the task's cost. Also checks the
keys and values docs/formats.md section 3 promises.

Usage: check_graphml.py ITPLAN SCENARIO WORKDIR
"""
import gzip
import json
import math
import subprocess
import sys

import networkx as nx


def main():
    itplan, scenario, workdir = sys.argv[1:4]
    run = subprocess.run([itplan, "plan", scenario, "--out", workdir, "--graphml", "--graphml-gz"], capture_output=True,
                         text=True)
    if run.returncode != 0:
        sys.exit(f"itplan plan failed ({run.returncode}): {run.stderr}")
    plan = json.load(open(f"{workdir}/plan.json"))
    g = nx.read_graphml(f"{workdir}/roadmap.graphml")
    assert isinstance(g, nx.DiGraph), "the roadmap must be a directed graph"
    for key in ("scenario", "seed", "version"):
        assert key in g.graph, f"graph key {key} missing"
    assert g.graph["scenario"] == plan["scenario"] and int(g.graph["seed"]) == plan["seed"]

    # networkx drops <data> elements whose text is empty: an absent string key is "".
    for _, d in g.nodes(data=True):
        d.setdefault("agent_type", "")
        d.setdefault("task", "")
        d.setdefault("robot", "")
    for _, _, d in g.edges(data=True):
        d.setdefault("template", "")
    roles = {"roadmap", "template", "interaction", "task_start", "task_goal"}
    for n, d in g.nodes(data=True):
        for key in ("agent_type", "role", "x", "y", "theta", "task"):
            assert key in d, f"node {n} lacks {key}"
        assert d["role"] in roles, d["role"]
        assert all(math.isfinite(d[k]) for k in ("x", "y", "theta"))
        assert (d["agent_type"] == "") == (d["role"] in ("task_start", "task_goal"))
    for u, v, d in g.edges(data=True):
        for key in ("kind", "weight", "template", "placement", "checked"):
            assert key in d, f"edge {u}-{v} lacks {key}"
        assert math.isfinite(d["weight"]) and d["weight"] >= 0
        if d["kind"] == "task":
            assert d["weight"] == 0
            assert g.nodes[u]["role"] == "task_start" or g.nodes[v]["role"] == "task_goal"
            assert g.nodes[v]["role"] != "task_start" and g.nodes[u]["role"] != "task_goal"
        if d["kind"] == "interaction":
            assert d["template"] != "" and d["placement"] >= 0
        else:
            assert d["template"] == "" and d["placement"] == -1

    # Each robot's start vertex: named, in its layer, at the pose its trajectory starts from.
    starts = {d["robot"]: d for _, d in g.nodes(data=True) if d["robot"]}
    for r in plan["schedule"]["robots"]:
        d = starts.get(r["robot"])
        assert d is not None, f"no start vertex for {r['robot']}"
        t0 = r["trajectory"][0]
        assert (d["x"], d["y"], d["theta"]) == (t0[1], t0[2], t0[3]), (d, t0)
        assert d["role"] == "roadmap" and d["agent_type"] != ""
    assert len(starts) == len(plan["schedule"]["robots"]), "one start vertex per robot, no more"

    # The compressed file holds the same text.
    with gzip.open(f"{workdir}/roadmap.graphml.gz", "rb") as f:
        assert f.read() == open(f"{workdir}/roadmap.graphml", "rb").read(), "roadmap.graphml.gz differs"

    checked = 0
    for task in plan["tasks"]:
        if task["status"] != "solved":
            continue
        start = [n for n, d in g.nodes(data=True) if d["role"] == "task_start" and d["task"] == task["task"]]
        goal = [n for n, d in g.nodes(data=True) if d["role"] == "task_goal" and d["task"] == task["task"]]
        assert len(start) == 1 and len(goal) == 1
        length = nx.shortest_path_length(g, start[0], goal[0], weight="weight")
        # The search's path is the shortest; smoothing only ever shortens what is
        # planned (a detour in the schedule may make what is driven, `cost`, longer).
        searched = task["roadmap_cost"]
        assert abs(length - searched) <= 1e-9 * max(1.0, searched), (length, searched)
        planned = task.get("planned_cost", task["cost"])
        assert planned <= searched + 1e-9 * max(1.0, searched), (planned, searched)
        checked += 1
    assert checked > 0, "no solved task to check"
    print(f"{scenario}: {g.number_of_nodes()} nodes, {g.number_of_edges()} edges; "
          f"shortest paths match the roadmap costs of {checked} task(s)")


if __name__ == "__main__":
    main()
