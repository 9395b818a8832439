"""A plan and a scenario as Python records: events, subtasks and tasks as
dicts and pandas DataFrames, trajectories sampled every dt seconds,
Scenario.to_yaml, placements and agent types; each checked against
plan.json (read by Python's json) or the scenario file (read by PyYAML)."""
import json
import math
import os

import numpy
import pandas
import pytest
import yaml

import itplan

from support import EXAMPLES, without_timings


@pytest.fixture(scope="module")
def harbour():
    return itplan.plan(itplan.load(os.path.join(EXAMPLES, "harbour.yaml")), seed=7)


def test_events_are_plan_jsons_with_the_same_keys(harbour):
    raw = json.loads(harbour.to_json())["schedule"]["events"]
    events = harbour.events()
    assert len(events) == len(raw) > 0
    assert all(set(e) == {"time", "event", "task", "robot", "to", "placement", "duration"} for e in events)
    for e, r in zip(events, raw):
        assert e["time"] == r["time"] and e["event"] == r["event"] and e["robot"] == r["robot"]
        assert e["to"] == r.get("to") and e["duration"] == r.get("duration", 0.0)
    assert [e["time"] for e in events] == sorted(e["time"] for e in events)


def test_subtasks_hold_the_payload_from_pickup_to_dropoff(harbour):
    d = harbour.to_dict()
    subs = harbour.subtasks()
    assert len(subs) == sum(len(t["subtasks"]) for t in d["tasks"])
    for task in d["tasks"]:
        mine = [s for s in subs if s["task"] == task["task"]]
        assert [s["index"] for s in mine] == list(range(len(task["subtasks"])))
        events = [e for e in harbour.events() if e["task"] == task["task"]]
        pickup, dropoff = events[0], events[-1]
        assert pickup["event"] == "pickup" and dropoff["event"] == "dropoff"
        assert mine[0]["start_time"] == pickup["time"] and mine[-1]["end_time"] == dropoff["time"]
        for a, b, handoff in zip(mine, mine[1:], events[1:-1]):
            # The giver holds it until the hand-off begins, the receiver from when it ends.
            assert a["end_time"] == handoff["time"] and b["start_time"] == handoff["time"] + handoff["duration"]
            assert a["robot"] == handoff["robot"] and b["robot"] == handoff["to"]
            assert a["handoff_placement"] == handoff["placement"]
        assert mine[-1]["handoff_cost"] is None
        for s, raw in zip(mine, task["subtasks"]):
            assert s["start"] == tuple(raw["path"][0]) and s["end"] == tuple(raw["path"][-1])
            assert s["start_time"] <= s["end_time"]


def test_frames_are_numeric_and_agree_with_the_records(harbour):
    frames = harbour.to_frames()
    assert set(frames) == {"tasks", "subtasks", "events", "trajectories"}
    assert len(frames["events"]) == len(harbour.events())
    assert len(frames["subtasks"]) == len(harbour.subtasks())
    for name, column in (("events", "time"), ("subtasks", "start_time"), ("tasks", "cost"),
                         ("trajectories", "x")):
        assert pandas.api.types.is_float_dtype(frames[name][column]), (name, column, frames[name][column].dtype)
    # pandas' own sum of the task costs equals plan.json's.
    assert frames["tasks"]["cost"].sum() == pytest.approx(sum(t["cost"] for t in harbour.to_dict()["tasks"]))
    by_robot = frames["trajectories"].groupby("robot")["t"].count().to_dict()
    assert by_robot == {r["robot"]: len(r["trajectory"]) for r in harbour.to_dict()["schedule"]["robots"]}
    sampled = harbour.to_frames(dt=2.0)["trajectories"]
    assert set(sampled.groupby("robot")["t"].max()) == {harbour.horizon}


def _between(waypoints, t):
    """The pose at t from the waypoints, interpolated here: numpy for x and y, the short way round for theta."""
    ts = waypoints[:, 0]
    x, y = numpy.interp(t, ts, waypoints[:, 1]), numpy.interp(t, ts, waypoints[:, 2])
    k = min(max(int(numpy.searchsorted(ts, t, side="right")) - 1, 0), len(ts) - 1)
    if k + 1 >= len(ts) or t <= ts[0]:
        return x, y, waypoints[k if t > ts[0] else 0, 3]
    a, b = waypoints[k, 3], waypoints[k + 1, 3]
    turn = math.remainder(b - a, 2 * math.pi)
    f = 0.0 if ts[k + 1] == ts[k] else (t - ts[k]) / (ts[k + 1] - ts[k])
    return x, y, a + f * turn


def test_a_trajectory_sampled_every_dt_lies_on_its_waypoints(harbour):
    dt = 0.7
    for name in itplan.load(os.path.join(EXAMPLES, "harbour.yaml")).robots:
        waypoints = harbour.trajectory(name)
        samples = harbour.trajectory(name, dt=dt)
        assert samples.shape[1] == 4
        times = samples[:, 0]
        assert times[0] == 0.0 and times[-1] == harbour.horizon
        assert numpy.allclose(numpy.diff(times)[:-1], dt)
        assert 0 < times[-1] - times[-2] <= dt + 1e-9
        for t, x, y, theta in samples:
            ex, ey, etheta = _between(waypoints, t)
            assert (x, y) == pytest.approx((ex, ey), abs=1e-9), (name, t)
            assert math.remainder(theta - etheta, 2 * math.pi) == pytest.approx(0.0, abs=1e-9), (name, t)


def test_a_bad_dt_is_a_value_error(harbour):
    for dt in (0.0, -1.0, float("nan"), float("inf"), 1e-12):
        with pytest.raises(ValueError, match="dt"):
            harbour.trajectory("truck1", dt=dt)
    with pytest.raises(KeyError):
        harbour.trajectory("nobody", dt=1.0)


def test_to_yaml_loads_back_and_plans_the_same():
    path = os.path.join(EXAMPLES, "harbour.yaml")
    s = itplan.load(path)
    again = itplan.Scenario.from_yaml(s.to_yaml(), name="harbour-again.yaml")
    assert again.robots == s.robots and again.tasks == s.tasks and again.agent_types == s.agent_types
    assert without_timings(itplan.plan(again, seed=7).to_dict()) == without_timings(itplan.plan(s, seed=7).to_dict())


def test_placements_and_agent_types_are_the_files():
    path = os.path.join(EXAMPLES, "harbour.yaml")
    raw = yaml.safe_load(open(path))
    s = itplan.load(path)
    assert [p["template"] for p in s.placements] == [p["template"] for p in raw["placements"]]
    assert [p["pose"] for p in s.placements] == [tuple(float(v) for v in p["pose"]) for p in raw["placements"]]
    assert all(p["auto"] is None for p in s.placements)
    assert list(s.agent_types) == list(raw["agent_types"])
    truck = s.agent_types["truck"]
    assert truck["terrain"] == ["land"] and truck["footprint"] == {"box": (2.0, 1.0)} and truck["speed"] == 1.5
    assert truck["kinematics"] == {"model": "holonomic"}
    auto = itplan.load(os.path.join(EXAMPLES, "river-auto.yaml"))
    assert all(p["pose"] is None and p["auto"]["between"] == ("land", "water") for p in auto.placements)
    placed = itplan.place(auto, seed=7)
    poses = [p["pose"] for p in placed.placements]
    assert len(poses) == 2 and all(p is not None and len(p) == 3 for p in poses)
    # The poses plan.json says it planned with.
    assert [tuple(p["pose"]) for p in itplan.plan(auto, seed=7).to_dict()["placements"]] == poses
