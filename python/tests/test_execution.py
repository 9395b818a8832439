"""The execution graph from Python (docs/formats.md section 11): what
`itplan plan --execution` writes, its dependencies pointing at real steps
that the plan itself keeps in order."""
import json
import os
import subprocess

import itplan

from support import EXAMPLES, ITPLAN


def test_execution_is_what_plan_execution_writes(tmp_path):
    path = os.path.join(EXAMPLES, "harbour.yaml")
    run = subprocess.run([ITPLAN, "plan", path, "--out", str(tmp_path), "--seed", "7", "--execution"],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    with open(tmp_path / "plan.json") as f:
        cli = json.load(f)["execution"]
    graph = itplan.plan(itplan.load(path), seed=7).execution()
    assert graph == cli


def test_every_dependency_is_kept_by_the_plan():
    graph = itplan.plan(itplan.load(os.path.join(EXAMPLES, "harbour.yaml")), seed=7).execution()
    steps = {r["robot"]: r["steps"] for r in graph["robots"]}
    assert graph["steps"] == sum(len(s) for s in steps.values())
    kinds = {d["kind"] for d in graph["dependencies"]}
    assert "handoff" in kinds
    for d in graph["dependencies"]:
        waiting = steps[d["robot"]][d["step"]]
        awaited = steps[d["after"]["robot"]][d["after"]["step"]]
        assert awaited["end"] <= waiting["start"]
    for robot_steps in steps.values():
        for before, after in zip(robot_steps, robot_steps[1:]):
            assert before["end"] == after["start"]
