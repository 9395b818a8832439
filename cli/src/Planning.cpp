#include "Planning.hpp"

namespace itplan::cli {

planner::PlanResult plan_or_unplanned(planner::Planner& planner, planner::Status built,
                                      const planner::PlanRequest& request) {
  if (built == planner::Status::solved) return planner.plan(request);
  planner::PlanResult result;
  result.method = request.method;
  result.queried = request.tasks.empty() ? planner.scenario().tasks : request.tasks;
  planner::mark_unplanned(result, 0, built);
  return result;
}

}  // namespace itplan::cli
