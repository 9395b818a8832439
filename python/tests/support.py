"""What the Python tests share: where things are, and plans compared without their timings."""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = os.path.join(ROOT, "examples")
ITPLAN = os.environ.get("ITPLAN_EXE", os.path.join(ROOT, "build", "cli", "itplan"))


def without_timings(plan):
    """plan.json as a dict, its stats without the timing figures."""
    plan = dict(plan)
    plan["stats"] = {k: v for k, v in plan["stats"].items() if not k.endswith("_s")}
    return plan
