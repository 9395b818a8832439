#include <itplan/planner/PlanQuery.hpp>

namespace itplan::planner {

PlanResult plan_or_unplanned(Planner& planner, Status built, const PlanRequest& request) {
  if (built == Status::solved) return planner.plan(request);
  PlanResult result;
  result.method = request.method;
  result.queried = request.tasks.empty() ? planner.scenario().tasks : request.tasks;
  mark_unplanned(result, 0, built);
  return result;
}

}  // namespace itplan::planner
