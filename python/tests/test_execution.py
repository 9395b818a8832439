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


def test_execute_under_faults_is_what_itplan_execute_writes(tmp_path):
    path = os.path.join(EXAMPLES, "harbour.yaml")
    plan = itplan.plan(itplan.load(path), seed=7)
    plan_file = tmp_path / "plan.json"
    plan_file.write_text(plan.to_json())
    out = tmp_path / "run"
    run = subprocess.run([ITPLAN, "execute", str(plan_file), "--scenario", path, "--out", str(out),
                          "--delays", "0.05:1:30", "--breakdown", "boat1@20:40", "--close", "0@5:15",
                          "--seed", "3"], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    ran = plan.execute(delays=(0.05, 1, 30), breakdowns=[("boat1", 20, 40)], closures=["0@5:15"], seed=3)
    with open(out / "summary.json") as f:
        assert ran["summary"] == json.load(f)
    with open(out / "plan.json") as f:
        assert ran["history"] == json.load(f)
    with open(out / "faults.csv") as f:
        rows = f.read().splitlines()[1:]
    assert len(ran["faults"]) == len(rows)
    assert {"robot": "boat1", "kind": "breakdown", "start": 20.0, "end": 60.0} == {
        k: v for k, v in next(f for f in ran["faults"] if f["kind"] == "breakdown").items() if k != "where"}
    assert ran["summary"]["policy"] == "reorder"
    assert ran["summary"]["executed_makespan"] > plan.makespan
    # No faults: the history is the plan.
    calm = plan.execute()
    assert calm["history"]["schedule"] == json.loads(plan.to_json())["schedule"]
    assert calm["faults"] == []


def test_execute_names_a_bad_fault():
    plan = itplan.plan(itplan.load(os.path.join(EXAMPLES, "harbour.yaml")), seed=7)
    for kwargs, says in [({"breakdowns": ["nobody@3"]}, "the scenario has no robot nobody"),
                         ({"delays": (0.1, 9, 3)}, "MAX is below MIN"),
                         ({"closures": [(99, 1, 2)]}, "closures"),
                         ({"policy": "fastest"}, "no execution policy 'fastest'"),
                         ({"policy": "replan"}, "itplan.Session")]:
        try:
            plan.execute(**kwargs)
        except ValueError as e:
            assert says in str(e), str(e)
        else:
            raise AssertionError(f"{kwargs} was accepted")
