"""itplan.Planner (build once, many queries), itplan.place and the pictures
written from Python, against the command line's files."""
import os
import subprocess
import threading

import networkx
import pytest

import itplan

from support import EXAMPLES, ITPLAN, without_timings


def test_a_planner_answers_the_scenarios_tasks_as_plan_does():
    s = itplan.load(os.path.join(EXAMPLES, "harbour.yaml"))
    planner = itplan.Planner(s, seed=7)
    once = itplan.plan(s, seed=7).to_dict()
    for _ in range(2):  # the second query starts from the roadmap as built, too
        assert planner.plan().to_dict()["tasks"] == once["tasks"]


def test_a_planner_plans_other_tasks_and_forgets_them():
    planner = itplan.Planner(itplan.load(os.path.join(EXAMPLES, "river.yaml")), seed=7)
    p = planner.plan(tasks=[{"name": "back", "start": [95, 30], "goal": [5, 30], "radius": 1.0}])
    d = p.to_dict()
    assert [t["task"] for t in d["tasks"]] == ["back"] and p.status == "solved"
    assert [s["robot"] for s in d["tasks"][0]["subtasks"]] == ["truck2", "boat1", "truck1"]
    g = planner.roadmap()
    assert isinstance(g, networkx.MultiDiGraph)
    assert any(data.get("role") == "task_start" for _, data in g.nodes(data=True))
    planner.forget()
    assert not any(data.get("role") == "task_start" for _, data in planner.roadmap().nodes(data=True))
    robots = {data["robot"] for _, data in planner.roadmap().nodes(data=True) if data.get("robot")}
    assert robots == {"truck1", "truck2", "boat1"}
    for bad in ({"name": "bad", "start": [95], "goal": [5, 30]}, {"name": "bad", "goal": [5, 30]},
                {"name": 3, "start": [95, 30], "goal": [5, 30]}):
        with pytest.raises(ValueError, match=r"tasks\[1\]: expected \{'name': str"):
            planner.plan(tasks=[{"name": "fine", "start": [95, 30], "goal": [5, 30]}, bad])


def test_a_task_released_later_is_picked_up_no_sooner():
    planner = itplan.Planner(itplan.load(os.path.join(EXAMPLES, "river.yaml")), seed=7)
    d = planner.plan(tasks=[{"name": "late", "start": [5, 30], "goal": [95, 30], "release": 40.0}]).to_dict()
    assert d["tasks"][0]["release"] == 40.0
    pickup = [e["time"] for e in d["schedule"]["events"] if e["event"] == "pickup"]
    assert len(pickup) == 1 and pickup[0] >= 40.0


def test_one_planner_refuses_a_second_thread():
    text = open(os.path.join(EXAMPLES, "river.yaml")).read().replace("samples: 400", "samples: 20000")
    planner = itplan.Planner(itplan.Scenario.from_yaml(text), seed=1)
    errors = []
    started = threading.Event()

    def busy():
        started.set()
        for _ in range(20):
            planner.plan()

    worker = threading.Thread(target=busy)
    worker.start()
    started.wait()
    for _ in range(200):
        try:
            planner.plan()
        except RuntimeError as e:
            errors.append(str(e))
            break
    worker.join()
    assert errors and "another thread" in errors[0]


def test_place_resolves_as_the_command_line(tmp_path):
    path = os.path.join(EXAMPLES, "river-auto.yaml")
    placed = itplan.place(itplan.load(path), seed=7)
    assert "(placed)" in repr(placed) or placed.name == "river-auto"
    out = tmp_path / "placed.yaml"
    assert subprocess.run([ITPLAN, "place", path, "--out", str(out), "--seed", "7"], capture_output=True).returncode == 0
    assert without_timings(itplan.plan(placed, seed=7).to_dict()) == without_timings(
        itplan.plan(itplan.load(str(out)), seed=7).to_dict())


def test_pictures_are_the_librarys(tmp_path):
    path = os.path.join(EXAMPLES, "river.yaml")
    p = itplan.plan(itplan.load(path), seed=7)
    p.write_svg(str(tmp_path / "mine.svg"))
    p.write_html(str(tmp_path / "mine.html"))
    subprocess.run([ITPLAN, "plan", path, "--out", str(tmp_path), "--svg", "--no-roadmap", "--html"], check=True,
                   capture_output=True)
    assert (tmp_path / "mine.svg").read_text() == (tmp_path / "plan.svg").read_text()
    html = (tmp_path / "mine.html").read_text()
    assert html.startswith("<!DOCTYPE html>") and 'id="live"' in html


def test_plot_draws_the_plan(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    p = itplan.plan(itplan.load(os.path.join(EXAMPLES, "river.yaml")), seed=7)
    ax = itplan.plot(p)
    subtasks = sum(len(t["subtasks"]) for t in p.to_dict()["tasks"])
    paths = [line for line in ax.get_lines() if len(line.get_xdata()) > 1]
    assert len(paths) == subtasks
    assert ax.get_xlim() == (0.0, 100.0) and ax.get_ylim() == (0.0, 60.0)
    # What a person sees: the water's blue in the middle of the picture, a truck's path in orange.
    ax.figure.savefig(tmp_path / "plot.png", dpi=80)
    from PIL import Image

    image = Image.open(tmp_path / "plot.png").convert("RGB")
    colours = set(image.getdata())
    assert any(abs(r - 0x9e) < 12 and abs(g - 0xca) < 12 and abs(b - 0xe1) < 12 for r, g, b in colours)
    assert any(abs(r - 0xd9) < 12 and abs(g - 0x5f) < 12 and b < 20 for r, g, b in colours)
    plt.close(ax.figure)
