"""Online operation from Python and the command line: itplan.Session, and
`itplan simulate`'s figures recomputed by pandas from its arrivals.csv."""
import json
import os
import subprocess

import numpy
import pandas
import pytest

import itplan
from support import EXAMPLES, ITPLAN, without_timings

RIVER = os.path.join(EXAMPLES, "river.yaml")


def events_of(plan, task):
    return {e["event"]: e["time"] for e in json.loads(plan.to_json())["schedule"]["events"] if e["task"] == task
            and e["event"] != "handoff"}


def test_a_payload_added_while_the_boat_is_under_way_is_delivered_after_its_release():
    planner = itplan.Planner(itplan.load(RIVER), seed=7)
    with itplan.Session(planner) as session:
        first = session.add([{"name": "east", "start": [5, 30], "goal": [95, 30]}], now=0.0)
        assert first.status == "solved"
        plan = session.add([{"name": "west", "start": [95, 20], "goal": [5, 20]}], now=20.0)
        assert session.clock == 20.0
        assert events_of(plan, "west")["pickup"] >= 20.0  # released when added
        session.finish()
        history = session.history()
        document = json.loads(history.to_json())
        assert [t["task"] for t in document["tasks"]] == ["east", "west"]
        assert all(t["status"] == "solved" for t in document["tasks"])
        west = document["tasks"][1]
        assert west["release"] == 20.0
        assert west["service_time"] == pytest.approx(west["delivered"] - 20.0)
        # The past stands: the first plan's trajectories up to 20 s are the history's.
        for robot in ["truck1", "truck2", "boat1"]:
            a, b = first.trajectory(robot), history.trajectory(robot)
            for t in numpy.linspace(0.0, 20.0, 41):
                assert numpy.allclose([numpy.interp(t, a[:, 0], a[:, k]) for k in (1, 2)],
                                      [numpy.interp(t, b[:, 0], b[:, k]) for k in (1, 2)], atol=1e-9)
    # Closed: the planner plans again.
    assert planner.plan().status == "solved"


def test_a_session_borrows_its_planner_and_refuses_bad_tasks_unchanged():
    planner = itplan.Planner(itplan.load(RIVER), seed=7)
    session = itplan.Session(planner)
    session.add([{"name": "east", "start": [5, 30], "goal": [95, 30]}], now=0.0)
    with pytest.raises(RuntimeError, match="Session is open"):
        planner.plan()
    with pytest.raises(RuntimeError, match="Session is open"):
        itplan.Session(planner)
    before = without_timings(json.loads(session.plan().to_json()))
    with pytest.raises(ValueError, match="name"):
        session.add([{"name": "east", "start": [5, 20], "goal": [95, 20]}], now=5.0)
    with pytest.raises(ValueError, match="bounds"):
        session.add([{"name": "far", "start": [500, 20], "goal": [95, 20]}], now=5.0)
    with pytest.raises(ValueError, match="now"):
        session.add([{"name": "x", "start": [5, 20], "goal": [95, 20]}], now=float("nan"))
    with pytest.raises(ValueError, match="unknown key 'colour'"):
        session.add([{"name": "x", "start": [5, 20], "goal": [95, 20], "colour": "red"}], now=0.0)
    with pytest.raises(ValueError, match="no agent type can stand"):  # inside the river example's obstacle
        session.add([{"name": "walled", "start": [22.5, 25], "goal": [95, 20], "radius": 0.5}], now=0.0)
    with pytest.raises(ValueError, match="now must be"):
        session.advance(1e300)
    assert without_timings(json.loads(session.plan().to_json())) == before
    assert session.clock == 0.0
    session.advance(10.0)
    # The clock moves forward only: going back is an error, not ignored.
    with pytest.raises(ValueError, match="before the clock"):
        session.advance(5.0)
    with pytest.raises(ValueError, match="before the clock"):
        session.add([{"name": "y", "start": [5, 20], "goal": [95, 20]}], now=5.0)
    assert session.clock == 10.0
    session.close()
    with pytest.raises(RuntimeError, match="closed"):
        session.plan()
    assert planner.plan().status == "solved"


def test_simulate_summary_is_what_its_arrivals_csv_says(tmp_path):
    out = tmp_path / "sim"
    run = subprocess.run([ITPLAN, "simulate", os.path.join(EXAMPLES, "harbour.yaml"), "--out", str(out), "--rate", "2",
                          "--payloads", "8", "--seed", "3"], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    rows = pandas.read_csv(out / "arrivals.csv")
    summary = json.loads((out / "summary.json").read_text())
    assert list(rows.columns) == ["task", "release", "pickup", "delivered", "service_time", "replan_s", "status"]
    assert len(rows) == summary["payloads"] == 8
    assert (rows["status"] == "solved").all()
    assert (rows["pickup"] >= rows["release"] - 1e-9).all()
    assert numpy.allclose(rows["service_time"], rows["delivered"] - rows["release"], atol=1e-5)
    assert summary["delivered"] == rows["delivered"].notna().sum()
    assert summary["mean_service_s"] == pytest.approx(rows["service_time"].mean(), abs=1e-5)
    assert summary["p95_service_s"] == pytest.approx(numpy.percentile(rows["service_time"], 95), abs=1e-5)
    assert summary["p50_replan_s"] == pytest.approx(numpy.percentile(rows["replan_s"], 50), abs=1e-5)
    assert summary["p99_replan_s"] == pytest.approx(numpy.percentile(rows["replan_s"], 99), abs=1e-5)
    assert summary["span_s"] == pytest.approx(rows["delivered"].max(), abs=1e-5)
    assert summary["throughput_per_hour"] == pytest.approx(8 * 3600 / rows["delivered"].max(), rel=1e-6)
    assert summary["service_ratio"] == pytest.approx(summary["mean_service_s"] / summary["offline"]["mean_service_s"])
    assert "online/offline" in run.stdout
    # The same seed draws the same stream and gives the same history.
    again = tmp_path / "again"
    subprocess.run([ITPLAN, "simulate", os.path.join(EXAMPLES, "harbour.yaml"), "--out", str(again), "--rate", "2",
                    "--payloads", "8", "--seed", "3"], check=True, capture_output=True, timeout=600)
    assert (again / "tasks.jsonl").read_text() == (out / "tasks.jsonl").read_text()
    assert without_timings(json.loads((again / "plan.json").read_text())) == \
        without_timings(json.loads((out / "plan.json").read_text()))


HARBOUR = os.path.join(EXAMPLES, "harbour.yaml")


def robot_of(plan, task):
    document = json.loads(plan.to_json())
    return next(t for t in document["tasks"] if t["task"] == task)["subtasks"][0]["robot"]


def test_a_session_told_of_a_breakdown_gives_the_task_to_another_and_strands_what_it_holds():
    planner = itplan.Planner(itplan.load(HARBOUR), seed=7)
    with itplan.Session(planner) as session:
        # Released later: not begun when its truck breaks down; two trucks start on the east bank.
        plan = session.add([{"name": "west", "start": [95, 14], "goal": [5, 14], "release": 60.0}], now=0.0)
        first = robot_of(plan, "west")
        plan = session.robot_down(first, t=5.0)
        assert session.down == {first: None}
        assert plan.status == "solved"
        carrier = robot_of(plan, "west")
        assert carrier != first
        # A payload on a robot down for good is stranded, named.
        pickup = events_of(plan, "west")["pickup"]
        plan = session.robot_down(carrier, t=pickup + 3.0)
        west = json.loads(plan.to_json())["tasks"][0]
        assert west["status"] == "stranded"
        assert west["stranded"] == {"robot": carrier, "since": pickup + 3.0}
        assert carrier in west["message"] and "west" in west["message"]
        assert plan.status == "stranded"
        # No truck is left on the east bank: a new payload there cannot be served, and says why.
        plan = session.add([{"name": "late", "start": [95, 40], "goal": [5, 40]}], now=pickup + 4.0)
        late = json.loads(plan.to_json())["tasks"][1]
        assert late["status"] == "infeasible"
        assert first in late["message"] and carrier in late["message"]


def test_a_session_told_of_a_late_robot_a_closed_dock_and_a_robot_up_again():
    planner = itplan.Planner(itplan.load(HARBOUR), seed=7)
    with itplan.Session(planner) as session:
        plan = session.add([{"name": "east", "start": [5, 30], "goal": [95, 30]}], now=0.0)
        carrier = robot_of(plan, "east")
        pickup, dropoff = events_of(plan, "east")["pickup"], events_of(plan, "east")["dropoff"]
        # 6 s after its pickup it is where it was planned 2 s after it: 4 s late.
        trajectory = plan.trajectory(carrier)
        x, y = (numpy.interp(pickup + 2.0, trajectory[:, 0], trajectory[:, k]) for k in (1, 2))
        now = pickup + 6.0
        # Within a tolerance of 5 s, that is on time: the plan stays.
        assert 0.0 < session.late_tolerance < 1.0  # the schedule's time step
        session.late_tolerance = 5.0
        assert session.late_tolerance == 5.0
        plan = session.report(carrier, t=now - 1.0, pose=[x, y, 0.0])
        assert events_of(plan, "east")["dropoff"] == dropoff
        with pytest.raises(ValueError, match="NaN"):
            session.late_tolerance = float("nan")
        session.late_tolerance = 0.0
        plan = session.report(carrier, t=now, pose=[x, y, 0.0])
        assert events_of(plan, "east")["dropoff"] == pytest.approx(dropoff + 4.0, abs=0.3)
        with pytest.raises(ValueError, match="not on its planned way"):
            session.report(carrier, t=now + 1.0, pose=[99.0, 59.0, 0.0])
        with pytest.raises(ValueError, match="no robot 'nobody'"):
            session.robot_down("nobody", t=now + 1.0)
        with pytest.raises(ValueError, match="placement"):
            session.close(17, from_=0.0, until=10.0)
        plan = session.close(3, from_=now, until=now + 400.0)
        plan = session.robot_down("truck3", t=now + 1.0, until=now + 100.0)
        assert session.down == {"truck3": now + 100.0}
        plan = session.robot_up("truck3", t=now + 20.0)
        assert session.down == {}
        session.finish()
        document = json.loads(session.history().to_json())
        assert document["tasks"][0]["status"] == "solved"
