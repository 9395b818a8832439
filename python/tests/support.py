"""What the Python tests share: where things are, and plans compared without their timings."""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = os.path.join(ROOT, "examples")
ITPLAN = os.environ.get("ITPLAN_EXE", os.path.join(ROOT, "build", "cli", "itplan"))
TIMINGS = {"preprocessing_s", "planning_s", "templates_s", "roadmaps_s", "search_s", "auction_s", "smoothing_s",
           "schedule_s"}


def without_timings(plan):
    """plan.json as a dict, its stats without the timing figures."""
    plan = dict(plan)
    plan["stats"] = {k: v for k, v in plan["stats"].items() if k not in TIMINGS}
    return plan
