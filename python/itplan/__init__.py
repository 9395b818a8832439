"""itplan: multi-robot planning with hand-offs by Interaction Templates.

    import itplan
    s = itplan.load("examples/river.yaml")
    p = itplan.plan(s, seed=7)
    print(p.status, p.makespan)
    p.trajectory("truck1")   # numpy array (n, 4): t, x, y, theta

See docs/formats.md section 5 for the whole interface.
"""
import json as _json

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


_itplan._set_input_error(InputError)

Scenario = _itplan.Scenario
Plan = _itplan.Plan
load = _itplan.load
plan = _itplan.plan


def _to_dict(self):
    """plan.json as Python objects."""
    return _json.loads(self.to_json())


Plan.to_dict = _to_dict

__all__ = ["InputError", "Scenario", "Plan", "load", "plan"]
