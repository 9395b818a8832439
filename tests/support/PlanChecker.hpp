// An independent checker of plan.json files: it reads the file, not the
// planner's structures, and re-derives everything it can from the scenario.
// Geometry is checked with the one definition of validity, at a quarter of the
// planner's resolution.
#pragma once

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace itplan::test {

struct CheckReport {
  std::vector<std::string> problems;
  bool ok() const { return problems.empty(); }
  std::string str() const {
    std::string out;
    for (const auto& p : problems) out += "\n  " + p;
    return out;
  }
};

// Every problem the checker finds in `plan` (plan.json as JSON) for the
// scenario and its free spaces (support/PlanChecker.cpp).
CheckReport check_plan(const scenario::Scenario& s, const std::vector<geometry::FreeSpace>& spaces,
                       const nlohmann::json& plan);

// The schedule's half (support/ScheduleChecker.cpp): adds its problems to `report`.
void check_schedule(const scenario::Scenario& s, const std::vector<geometry::FreeSpace>& spaces,
                    const nlohmann::json& plan, CheckReport& report);

}  // namespace itplan::test
