"""The itplan module as a Python user calls it: loading, bad input with its
place, planning equal to the command line, trajectories, threads, Ctrl-C."""
import _thread
import errno
import json
import os
import subprocess
import threading
import time

import numpy
import pytest

import itplan
import itplan.sweep

from support import EXAMPLES, ITPLAN, without_timings


@pytest.mark.parametrize("example", ["river", "field", "lake", "harbour", "tutorial", "river-auto", "east-river", "river-turning",
                                     "ferry-channel"])
def test_plan_equals_the_command_line(example, tmp_path):
    path = os.path.join(EXAMPLES, f"{example}.yaml")
    for seed in (7, 42):
        run = subprocess.run([ITPLAN, "plan", path, "--out", str(tmp_path), "--seed", str(seed)],
                             capture_output=True, text=True, timeout=600)
        assert run.returncode == 0, run.stderr
        with open(tmp_path / "plan.json") as f:
            cli = json.load(f)
        p = itplan.plan(itplan.load(path), seed=seed)
        assert p.status == "solved"
        assert without_timings(json.loads(p.to_json())) == without_timings(cli)
        assert p.to_dict() == json.loads(p.to_json())


def test_the_baseline_too(tmp_path):
    path = os.path.join(EXAMPLES, "river.yaml")
    run = subprocess.run([ITPLAN, "plan", path, "--out", str(tmp_path), "--method", "tmp"], capture_output=True)
    assert run.returncode == 0
    with open(tmp_path / "plan.json") as f:
        cli = json.load(f)
    p = itplan.plan(itplan.load(path), method="tmp")
    assert without_timings(p.to_dict()) == without_timings(cli)
    with pytest.raises(ValueError, match="method must be one of 'it', 'tmp' \\(also 'ffrob'\\), not 'fast'"):
        itplan.plan(itplan.load(path), method="fast")


def test_methods_are_the_registry_itplan_methods_prints():
    methods = itplan.methods()
    assert [m["name"] for m in methods] == ["it", "tmp"]
    assert methods[1]["aliases"] == ["ffrob"]
    it = {p["name"]: p for p in methods[0]["params"]}
    assert it["improvement.iterations"]["default"] == "8" and it["insertion"]["range"] == "regret | order"
    listed = subprocess.run([ITPLAN, "methods"], capture_output=True, text=True, check=True).stdout
    for m in methods:
        for p in m["params"]:
            line = f"  {p['name']} ({p['kind']}, {p['range']}, default {p['default']}): {p['description']}"
            assert line in listed, line
    # The sweep's columns are the bench CSV's, typed by the same table.
    assert itplan.sweep.COLUMNS[1:] == [name for name, _ in itplan._itplan._bench_columns()]
    assert "makespan" in itplan.sweep.FLOATS and "handoffs" in itplan.sweep.INTEGERS
    assert itplan.sweep.TIMINGS == {"preprocessing_s", "planning_s", "task_planning_s", "schedule_s"}


def test_bad_input_has_its_place():
    text = open(os.path.join(EXAMPLES, "river.yaml")).read().replace("speed: 1.5", "speed: -1.5", 1)
    with pytest.raises(itplan.InputError) as caught:
        itplan.Scenario.from_yaml(text, name="mine.yaml")
    e = caught.value
    assert isinstance(e, ValueError)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "speed: -1.5" in l)
    assert (e.file, e.line, e.path) == ("mine.yaml", line, "agent_types.truck.speed")
    assert e.column == text.splitlines()[line - 1].index("-1.5") + 1
    assert e.message == "expected a positive speed, found -1.5"
    assert str(e) == f"mine.yaml:{line}:{e.column}: error: agent_types.truck.speed: expected a positive speed, found -1.5"
    # A missing file is what open() would raise, and an InputError too.
    path = os.path.join(EXAMPLES, "no-such.yaml")
    with pytest.raises(FileNotFoundError) as missing:
        itplan.load(path)
    e = missing.value
    assert isinstance(e, itplan.InputError) and isinstance(e, itplan.MissingFileError)
    assert (e.errno, e.filename) == (errno.ENOENT, path)
    assert e.message == "cannot read the file: no such file"
    assert e.diagnostics == [f"{path}:1:1: error: cannot read the file: no such file"]
    with pytest.raises(itplan.InputError) as folder:
        itplan.load(EXAMPLES)
    assert not isinstance(folder.value, FileNotFoundError)
    assert folder.value.message == "cannot read the file: it is a directory"


def test_trajectory_is_the_schedule():
    s = itplan.load(os.path.join(EXAMPLES, "river.yaml"))
    p = itplan.plan(s, seed=7)
    schedule = {r["robot"]: r["trajectory"] for r in p.to_dict()["schedule"]["robots"]}
    assert s.robots == list(schedule)
    for robot, samples in schedule.items():
        t = p.trajectory(robot)
        assert isinstance(t, numpy.ndarray) and t.shape == (len(samples), 4)
        assert numpy.array_equal(t, numpy.array(samples))
    with pytest.raises(KeyError):
        p.trajectory("nobody")


def test_the_makespan_has_its_lower_bound():
    p = itplan.plan(itplan.load(os.path.join(EXAMPLES, "harbour.yaml")), seed=7)
    stats = p.to_dict()["stats"]
    assert p.makespan_lower_bound == stats["makespan_lower_bound"]
    assert stats["makespan_bound"]["delivery"] <= p.makespan_lower_bound <= p.makespan
    assert p.makespan_lower_bound == max(stats["makespan_bound"]["delivery"], stats["makespan_bound"]["workload"])


def test_two_threads_plan_at_once_and_agree():
    scenarios = [itplan.load(os.path.join(EXAMPLES, f"{name}.yaml")) for name in ("harbour", "field")]
    alone = [without_timings(itplan.plan(s, seed=3).to_dict()) for s in scenarios]
    together = [None, None]

    def run(i):
        together[i] = without_timings(itplan.plan(scenarios[i], seed=3).to_dict())

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert together == alone


def test_ctrl_c_stops_a_plan(tmp_path):
    # A roadmap of 200,000 samples a layer takes many seconds to build.
    text = open(os.path.join(EXAMPLES, "river.yaml")).read().replace("samples: 400", "samples: 200000")
    s = itplan.Scenario.from_yaml(text)
    timer = threading.Timer(0.5, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        itplan.plan(s)
    stopped = time.monotonic() - start
    timer.cancel()
    print(f"interrupted after {stopped:.2f} s (0.5 s after the start)")
    # The module still plans afterwards.
    assert itplan.plan(itplan.load(os.path.join(EXAMPLES, "river.yaml"))).status == "solved"


def test_help_reads_well():
    assert "Plans every task" in itplan.plan.__doc__
    assert "numpy array" in itplan.Plan.trajectory.__doc__
    assert os.path.exists(os.path.join(os.path.dirname(itplan.__file__), "__init__.pyi"))


def test_version_and_reprs_say_what_they_are():
    cli = subprocess.run([ITPLAN, "--version"], capture_output=True, text=True, check=True).stdout.strip()
    assert cli == f"itplan {itplan.__version__}" and itplan.__version__.count(".") == 2
    s = itplan.load(os.path.join(EXAMPLES, "river.yaml"))
    assert repr(s) == "<itplan.Scenario 'river': 3 robots, 1 tasks>"
    planner = itplan.Planner(s, seed=7)
    assert repr(planner).startswith("<itplan.Planner 'river': 3 robots, ") and repr(planner).endswith(" vertices>")
    p = planner.plan()
    assert repr(p).startswith("<itplan.Plan solved, makespan ")
    with itplan.Session(planner) as session:
        session.advance(12.5)
        assert repr(session) == "<itplan.Session at clock 12.5 s>"
        assert repr(planner).endswith(", in a session>")


def test_loader_warnings_are_python_warnings(tmp_path):
    text = open(os.path.join(EXAMPLES, "river.yaml")).read().replace("  samples: 400", "  samples: 400\n  sample: 5")
    with pytest.warns(itplan.ScenarioWarning, match="unknown key 'sample'; did you mean 'samples'") as caught:
        s = itplan.Scenario.from_yaml(text, name="mine.yaml")
    assert [str(w.message) for w in caught] == s.warnings
    assert caught[0].filename == __file__  # said where the caller loads it
    path = tmp_path / "mine.yaml"
    path.write_text(text)
    with pytest.warns(itplan.ScenarioWarning):
        itplan.load(str(path))
