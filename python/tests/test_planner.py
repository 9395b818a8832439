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


def _svg_fills(svg, cls):
    """title -> fill colour of each group of class `cls` in plan.svg (read by Python's XML parser)."""
    import xml.etree.ElementTree as ET

    ns = "{http://www.w3.org/2000/svg}"
    out = {}
    for g in ET.parse(svg).getroot().iter(ns + "g"):
        if g.get("class") == cls:
            shape = next(e for e in g if e.tag in (ns + "path", ns + "circle"))
            out[g.find(ns + "title").text] = shape.get("fill")
    return out


def _rgb(hex_colour):
    return tuple(int(hex_colour[i:i + 2], 16) for i in (1, 3, 5))


def test_plot_draws_the_plan_in_plan_svgs_colours(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from PIL import Image

    path = os.path.join(EXAMPLES, "harbour.yaml")
    p = itplan.plan(itplan.load(path), seed=7)
    subprocess.run([ITPLAN, "plan", path, "--out", str(tmp_path), "--svg", "--seed", "7"], check=True,
                   capture_output=True)
    fills = _svg_fills(tmp_path / "plan.svg", "robot")  # "truck1 (truck)" -> "#d95f02"
    fig, ax = plt.subplots(figsize=(10, 6))
    itplan.plot(p, ax=ax)
    d = p.to_dict()
    flows = [line for line in ax.get_lines() if line.get_gid() == "flow"]
    assert len(flows) == sum(len(t["subtasks"]) for t in d["tasks"])
    # Both tasks' lines, each in its own colour.
    assert len({line.get_color() for line in flows}) == 2
    assert sum(1 for line in ax.get_lines() if line.get_gid() == "placement") == len(d["placements"]) == 4
    assert sum(1 for text in ax.texts if text.get_gid() == "handoff") == sum(
        1 for e in d["schedule"]["events"] if e["event"] == "handoff")
    assert sum(1 for line in ax.get_lines() if line.get_gid() in ("task-start", "task-goal")) == 4
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    for text in ("truck", "boat", "A: eastbound", "B: westbound", "hand-off", "template placement"):
        assert text in legend, legend
    assert ax.get_xlim() == (0.0, 100.0) and ax.get_ylim() == (0.0, 60.0)
    # What a person sees: each robot in the colour plan.svg gives its type, a dock in white.
    fig.savefig(tmp_path / "plot.png", dpi=100)
    image = Image.open(tmp_path / "plot.png").convert("RGB")
    height = image.height

    def pixel(x, y):
        px, py = ax.transData.transform((x, y))
        return image.getpixel((int(round(px)), int(round(height - py))))

    for robot in d["schedule"]["robots"]:
        _, x, y, _ = robot["trajectory"][0]
        title = next(t for t in fills if t.startswith(robot["robot"] + " "))
        seen, wanted = pixel(x, y), _rgb(fills[title])
        assert all(abs(a - b) < 25 for a, b in zip(seen, wanted)), (robot["robot"], seen, wanted)
    for placement in d["placements"]:
        x, y, _ = placement["pose"]
        assert all(v > 235 for v in pixel(x, y)), (placement, pixel(x, y))
    plt.close(fig)
