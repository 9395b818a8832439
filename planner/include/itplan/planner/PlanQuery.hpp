// A query for a caller that builds under a time limit (the command line, the
// Python module): when building ran out, every task is marked as the build's
// status says, so that plan.json and bench rows still list them.
#pragma once

#include <itplan/planner/Planner.hpp>

namespace itplan::planner {

// planner.plan(request) when `built` is solved; otherwise the request's tasks
// (the scenario's when it names none), each marked `built`.
PlanResult plan_or_unplanned(Planner& planner, Status built, const PlanRequest& request);

}  // namespace itplan::planner
