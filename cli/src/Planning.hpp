// A query for a command, also when building ran out of time: then every task
// is marked as the build's status says, so plan.json and the CSV rows still
// list them.
#pragma once

#include <itplan/planner/Planner.hpp>

namespace itplan::cli {

planner::PlanResult plan_or_unplanned(planner::Planner& planner, planner::Status built,
                                      const planner::PlanRequest& request);

}  // namespace itplan::cli
