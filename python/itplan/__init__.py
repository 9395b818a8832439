"""itplan: multi-robot planning with hand-offs by Interaction Templates.

    import itplan
    s = itplan.load("examples/river.yaml")
    p = itplan.plan(s, seed=7)
    print(p.status, p.makespan)
    p.trajectory("truck1")   # numpy array (n, 4): t, x, y, theta

See docs/formats.md section 5 for the whole interface.
"""
import json as _json
import math as _math
import warnings as _warnings

from . import _itplan


class InputError(ValueError):
    """A scenario that does not load: `file`, `line`, `column`, `path` and
    `message` of its first error; `diagnostics` lists every problem as the
    command line prints it, and str() is those lines."""

    file = None
    line = None
    column = None
    path = None
    message = None
    diagnostics = ()


class MissingFileError(FileNotFoundError, InputError):
    """A scenario file that is not there: a FileNotFoundError (errno ENOENT,
    `filename`), and an InputError with its `diagnostics`."""


_itplan._set_input_error(InputError, MissingFileError)

Scenario = _itplan.Scenario
Plan = _itplan.Plan
Planner = _itplan.Planner
Session = _itplan.Session


class ScenarioWarning(UserWarning):
    """What the loader warns of (an unknown key, say), as the command line
    prints it; also kept in `Scenario.warnings`."""


def _warned(scenario):
    for text in scenario.warnings:
        _warnings.warn(text, ScenarioWarning, stacklevel=3)
    return scenario


def load(path):
    """Loads and checks a scenario file; raises InputError at its line
    (MissingFileError when it is not there), warns ScenarioWarning for each
    loader warning."""
    return _warned(_itplan.load(path))


_scenario_from_yaml = _itplan.Scenario.from_yaml


def _from_yaml(text, name="<string>"):
    """The scenario in YAML text; `name` stands for the file in messages.
    Warns ScenarioWarning for each loader warning."""
    return _warned(_scenario_from_yaml(text, name))


Scenario.from_yaml = staticmethod(_from_yaml)

plan = _itplan.plan
place = _itplan.place
import_map = _itplan.import_map
methods = _itplan.methods


def georef(scenario, points, *, from_="wgs84", to="local"):
    """The points ((x, y) pairs) converted between the scenario's frames:
    "wgs84" (longitude, latitude in degrees), "map" (the coordinates of its
    world.georef CRS: a UTM zone's, a ROS map's frame) and "local" (the
    world's own metres, where robots and tasks are given); an (n, 2) numpy
    array. As `itplan georef`. ValueError when the world has no georef, or no
    place on the Earth for wgs84."""
    return _itplan.georef(scenario, [tuple(p) for p in points], from_=from_, to=to)
__version__ = _itplan.__version__
DEFAULT_SEED = _itplan.DEFAULT_SEED  # the seed of a plan whose scenario and caller name none


def _to_dict(self):
    """plan.json as Python objects."""
    return _json.loads(self.to_json())


Plan.to_dict = _to_dict


def _roadmap(self):
    """The combined roadmap as a networkx.MultiDiGraph with the GraphML keys
    of docs/formats.md section 3 (networkx from Debian's python3-networkx)."""
    import networkx

    return networkx.parse_graphml(self._roadmap_graphml(), force_multigraph=True)


Planner.roadmap = _roadmap

_EVENT_KEYS = ("time", "event", "task", "robot", "to", "placement", "duration")


def _events(self):
    """The schedule's events in time order, one dict each with the same keys
    (time, event, task, robot, to, placement, duration; to and placement
    None and duration 0 for a pickup or a dropoff)."""
    out = []
    for e in self.to_dict()["schedule"]["events"]:
        row = {k: e.get(k) for k in _EVENT_KEYS}
        row["duration"] = e.get("duration", 0.0)
        out.append(row)
    return out


def _subtasks(self):
    """Every subtask (one robot's part of a task's flow) as a dict: task,
    index (within the task), robot, agent_type, duration (s), cost of the
    hand-off that ends it (handoff_cost, None for the last), its template
    and placement, the path's first and last (x, y, theta), and, when it was
    scheduled, start_time and end_time: from the pickup (or from receiving
    the payload) to the hand-off (or the dropoff)."""
    d = self.to_dict()
    events = {}
    for e in d["schedule"]["events"]:
        events.setdefault(e["task"], []).append(e)
    out = []
    for task in d["tasks"]:
        # The times the payload changes hands: pickup, each hand-off, dropoff.
        times = []
        for e in events.get(task["task"], []):
            times.append((e["time"], e["time"] + e.get("duration", 0.0)))
        for i, sub in enumerate(task["subtasks"]):
            handoff = sub["handoff"]
            scheduled = len(times) == len(task["subtasks"]) + 1
            out.append({
                "task": task["task"], "index": i, "robot": sub["robot"], "agent_type": sub["agent_type"],
                "duration": sub["duration"],
                "handoff_cost": handoff["cost"] if handoff else None,
                "handoff_template": handoff["template"] if handoff else None,
                "handoff_placement": handoff["placement"] if handoff else None,
                "start": tuple(sub["path"][0]) if sub["path"] else None,
                "end": tuple(sub["path"][-1]) if sub["path"] else None,
                "start_time": times[i][1] if scheduled else None,
                "end_time": times[i + 1][0] if scheduled else None,
            })
    return out


def _tasks(self):
    """Every task as a dict: task, status, release, cost, delivered,
    service_time (None where plan.json has none), subtasks (how many),
    message."""
    keys = ("task", "status", "release", "cost", "delivered", "service_time")
    return [dict({k: t.get(k) for k in keys}, subtasks=len(t["subtasks"]), message=t.get("message"))
            for t in self.to_dict()["tasks"]]


def _to_frames(self, dt=None):
    """The plan as pandas DataFrames (pandas from Debian's python3-pandas):
    a dict of "tasks", "subtasks" and "events" (the records of tasks(),
    subtasks() and events()) and "trajectories" (robot, t, x, y, theta: each
    robot's waypoints, or with dt its poses every dt seconds, as
    trajectory(robot, dt))."""
    import pandas

    rows = []
    for r in self.to_dict()["schedule"]["robots"]:
        for t, x, y, theta in self.trajectory(r["robot"], dt=dt).tolist():
            rows.append((r["robot"], t, x, y, theta))
    frames = {
        "tasks": pandas.DataFrame(self.tasks(), columns=["task", "status", "release", "cost", "delivered",
                                                         "service_time", "subtasks", "message"]),
        "subtasks": pandas.DataFrame(self.subtasks(), columns=[
            "task", "index", "robot", "agent_type", "duration", "handoff_cost", "handoff_template",
            "handoff_placement", "start", "end", "start_time", "end_time"]),
        "events": pandas.DataFrame(self.events(), columns=list(_EVENT_KEYS)),
        "trajectories": pandas.DataFrame(rows, columns=["robot", "t", "x", "y", "theta"]),
    }
    for name, columns in (("tasks", ["release", "cost", "delivered", "service_time"]),
                          ("subtasks", ["duration", "handoff_cost", "start_time", "end_time"]),
                          ("events", ["time", "duration"])):
        frames[name][columns] = frames[name][columns].astype(float)
    return frames


Plan.events = _events
Plan.subtasks = _subtasks
Plan.tasks = _tasks
Plan.to_frames = _to_frames


def plot(plan, ax=None, legend=True):
    """Draws the world and the plan with matplotlib (for notebooks) in the
    colours of plan.svg: terrain, obstacles, template placements (docks) as
    white squares with their heading, each subtask's path in its task's
    colour outlined in its agent type's, hand-offs as rings labelled A1, B1
    (task letter, number within the task), each task's start (circle) and
    goal (star), each robot at its start in its type's colour, and a legend
    of types, tasks and markers. Returns the axes."""
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Polygon as Patch

    if ax is None:
        _, ax = plt.subplots()
    scene = plan._scene()
    x0, y0, x1, y1 = scene["bounds"]
    extent = max(x1 - x0, y1 - y0)
    ax.add_patch(Patch([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], closed=True, facecolor=scene["default_colour"],
                       edgecolor="#222222", zorder=0))
    for region in scene["terrain"]:
        ax.add_patch(Patch(region["polygon"], closed=True, facecolor=region["colour"], edgecolor="none", zorder=0))
        for hole in region["holes"]:
            ax.add_patch(Patch(hole, closed=True, facecolor=scene["default_colour"], edgecolor="none", zorder=0))
    for obstacle in scene["obstacles"]:
        ax.add_patch(Patch(obstacle, closed=True, facecolor=scene["obstacle_colour"], edgecolor="#222222", zorder=1))
    type_colour = {t["name"]: t["colour"] for t in scene["agent_types"]}
    task_of = {t["name"]: t for t in scene["tasks"]}
    d = plan.to_dict()
    at_spot = {}  # hand-offs drawn so far at each spot: later ones fan out to the right
    for task in d["tasks"]:
        colour = task_of[task["task"]]["colour"]
        number = 0
        for i, sub in enumerate(task["subtasks"]):
            xs, ys = zip(*[(q[0], q[1]) for q in sub["path"]])
            ax.plot(xs, ys, color=type_colour[sub["agent_type"]], linewidth=5, solid_capstyle="round", zorder=3)
            ax.plot(xs, ys, color=colour, linewidth=2, solid_capstyle="round", zorder=4, gid="flow")
            if sub["handoff"] is not None and i + 1 < len(task["subtasks"]):
                number += 1
                nxt = task["subtasks"][i + 1]["path"][0]
                spot = (0.5 * (xs[-1] + nxt[0]), 0.5 * (ys[-1] + nxt[1]))
                key = (round(spot[0], 6), round(spot[1], 6))
                k = at_spot.get(key, 0)
                at_spot[key] = k + 1
                # A ring on a leader above the spot, as plan.svg draws it, so that the dock shows.
                ax.annotate(task_of[task["task"]]["letter"] + str(number), spot, xytext=(22 * k, 20),
                            textcoords="offset points", ha="center", va="center", fontsize=7, fontweight="bold",
                            bbox={"boxstyle": "circle,pad=0.3", "facecolor": scene["handoff_colour"],
                                  "edgecolor": colour, "linewidth": 2},
                            arrowprops={"arrowstyle": "-", "color": "#222222", "lw": 1}, zorder=7, gid="handoff")
    for p in scene["placements"]:
        x, y, theta = p["pose"]
        ax.plot(x, y, "s", markersize=8, markerfacecolor="white", markeredgecolor="#222222", zorder=5,
                gid="placement")
        ax.annotate("", (x + 0.03 * extent * _math.cos(theta), y + 0.03 * extent * _math.sin(theta)), (x, y),
                    arrowprops={"arrowstyle": "->", "color": "#222222", "lw": 1.5}, zorder=5)
    for t in scene["tasks"]:
        ax.plot(*t["start"], "o", markersize=9, markerfacecolor="none", markeredgecolor=t["colour"],
                markeredgewidth=2, zorder=5, gid="task-start")
        ax.plot(*t["goal"], "*", markersize=13, markerfacecolor=t["colour"], markeredgecolor="#222222", zorder=5,
                gid="task-goal")
    # Robots at their starts: the footprint, but never smaller than a marker.
    outline = {t["name"]: t["outline"] for t in scene["agent_types"]}
    for r in scene["robots"]:
        x, y, theta = r["start"]
        c, s_ = _math.cos(theta), _math.sin(theta)
        corners = [(x + c * px - s_ * py, y + s_ * px + c * py) for px, py in outline[r["type"]]]
        ax.add_patch(Patch(corners, closed=True, facecolor=type_colour[r["type"]], edgecolor="#222222", zorder=8))
        ax.plot(x, y, "o", markersize=6, markerfacecolor=type_colour[r["type"]], markeredgecolor="#222222", zorder=8,
                gid="robot")
        ax.annotate(r["name"], (x, y), textcoords="offset points", xytext=(0, 7), ha="center", fontsize=8, zorder=9)
    if legend:
        handles = [Line2D([], [], color=t["colour"], linewidth=5, label=t["name"]) for t in scene["agent_types"]]
        handles += [Line2D([], [], color=t["colour"], linewidth=2, label=f"{t['letter']}: {t['name']}")
                    for t in scene["tasks"]]
        handles += [
            Line2D([], [], marker="o", linestyle="none", markersize=10, markerfacecolor=scene["handoff_colour"],
                   markeredgecolor="#222222", label="hand-off"),
            Line2D([], [], marker="s", linestyle="none", markerfacecolor="white", markeredgecolor="#222222",
                   label="template placement"),
            Line2D([], [], marker="o", linestyle="none", markerfacecolor="none", markeredgecolor="#222222",
                   label="task start"),
            Line2D([], [], marker="*", linestyle="none", markersize=11, markerfacecolor="#888888",
                   markeredgecolor="#222222", label="task goal"),
        ]
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    km = extent >= 5000
    if km:
        from matplotlib.ticker import FuncFormatter

        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v / 1000:g}"))
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v / 1000:g}"))
    ax.set_xlabel("x (km)" if km else "x (m)")
    ax.set_ylabel("y (km)" if km else "y (m)")
    return ax


__all__ = ["InputError", "MissingFileError", "ScenarioWarning", "Scenario", "Plan", "Planner", "Session", "load", "plan", "place", "import_map", "methods", "georef", "plot", "DEFAULT_SEED"]
