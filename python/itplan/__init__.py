"""itplan: multi-robot planning with hand-offs by Interaction Templates.

    import itplan
    s = itplan.load("examples/river.yaml")
    p = itplan.plan(s, seed=7)
    print(p.status, p.makespan)
    p.trajectory("truck1")   # numpy array (n, 4): t, x, y, theta

See docs/formats.md section 5 for the whole interface.
"""
import json as _json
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

_TERRAIN = {"water": "#9ecae1", "land": "#f1e9d2"}
_TYPES = ["#d95f02", "#1d3f8f", "#1b9e77", "#7570b3", "#e7298a", "#66a61e", "#a6761d"]


def plot(plan, ax=None):
    """Draws the world and the plan with matplotlib (for notebooks): terrain,
    obstacles, each subtask's path in its agent type's colour, hand-offs as
    circles, each robot's start; returns the axes."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon as Patch

    if ax is None:
        _, ax = plt.subplots()
    world = plan._world()
    x0, y0, x1, y1 = world["bounds"]
    ax.add_patch(Patch([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], closed=True,
                       facecolor=_TERRAIN.get(world["default_terrain"], "#e5d8f0"), edgecolor="#222222"))
    for region in world["terrain"]:
        ax.add_patch(Patch(region["polygon"], closed=True, facecolor=_TERRAIN.get(region["kind"], "#e5d8f0"),
                           edgecolor="none"))
        for hole in region["holes"]:
            ax.add_patch(Patch(hole, closed=True, facecolor=_TERRAIN.get(world["default_terrain"], "#e5d8f0"),
                               edgecolor="none"))
    for obstacle in world["obstacles"]:
        ax.add_patch(Patch(obstacle, closed=True, facecolor="#5b5b5b", edgecolor="#222222"))
    d = plan.to_dict()
    types = sorted({s["agent_type"] for t in d["tasks"] for s in t["subtasks"]})
    for task in d["tasks"]:
        for sub in task["subtasks"]:
            xs, ys = zip(*[(q[0], q[1]) for q in sub["path"]])
            ax.plot(xs, ys, color=_TYPES[types.index(sub["agent_type"]) % len(_TYPES)], linewidth=2.5,
                    label=f"{task['task']}: {sub['robot']}")
            if sub["handoff"] is not None:
                ax.plot(xs[-1], ys[-1], "o", markersize=9, markerfacecolor="#ffb000", markeredgecolor="#222222")
    for r in d["schedule"]["robots"]:
        t, x, y, _ = r["trajectory"][0]
        ax.plot(x, y, "s", color="#222222", markersize=5)
        ax.annotate(r["robot"], (x, y), textcoords="offset points", xytext=(0, 6), ha="center", fontsize=8)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    return ax

__all__ = ["InputError", "Scenario", "Plan", "Planner", "Session", "load", "plan", "place", "import_map", "plot", "DEFAULT_SEED"]
