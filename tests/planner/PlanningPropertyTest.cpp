// Properties of the planner over seeds and randomised worlds.
#include "support/Planning.hpp"
#include "support/RandomWorlds.hpp"
#include "support/SolvedCases.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

namespace itplan::test {
namespace {

RC_GTEST_PROP(PlannerProperties, AStarAndDijkstraFindTheSameCost, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000000);
  const std::string river = example("river");
  const Planned astar = plan_scenario(river, seed);
  const Planned dijkstra = plan_scenario(replaced(river, "search: astar", "search: dijkstra"), seed);
  RC_ASSERT(astar.result.status == dijkstra.result.status);
  if (astar.result.status == planner::Status::solved)
    // The searches' cost: smoothing may then shorten two equally short paths differently.
    RC_ASSERT(std::abs(astar.result.tasks[0].roadmap_cost - dijkstra.result.tasks[0].roadmap_cost) < 1e-9);
}

RC_SOLVED_PROP(PlannerProperties, EveryPlanOnARandomRiverPassesTheChecker) {
  const std::string text = random_river();
  RC_LOG() << text;
  const Planned p = plan_scenario(text, *rc::gen::inRange<std::uint64_t>(1, 1000));
  if (!p.check.ok()) RC_FAIL(p.check.str());
  RC_TAG(p.json["status"].get<std::string>(), p.json["stats"]["give_ways"].get<int>() > 0 ? "gave way" : "");
  if (p.result.status == planner::Status::solved) {
    RC_ASSERT(p.types().size() == 3u);  // the river is always crossed by boat
    RC_ASSERT(p.types()[1] == "boat");
  }
  return p.result.status == planner::Status::solved;
}

RC_SOLVED_PROP(PlannerProperties, EveryScheduleInARandomYardPassesTheChecker) {
  const std::string text = random_yard();
  RC_LOG() << text;
  const Planned p = plan_scenario(text, *rc::gen::inRange<std::uint64_t>(1, 1000));
  if (!p.check.ok()) RC_FAIL(p.check.str());
  // How often the schedule, rather than the roadmap, is what fails.
  bool unschedulable = false;
  for (const auto& t : p.result.tasks)
    unschedulable = unschedulable || t.message.find("no collision-free") != std::string::npos;
  RC_TAG(p.json["status"].get<std::string>(), unschedulable ? "unschedulable" : "");
  // Every solved task is in the schedule, delivered by its last subtask's robot.
  for (const auto& t : p.json["tasks"]) {
    if (t["status"] != "solved") continue;
    bool delivered = false;
    for (const auto& e : p.json["schedule"]["events"])
      delivered = delivered ||
                  (e["task"] == t["task"] && e["event"] == "dropoff" && e["robot"] == t["subtasks"].back()["robot"]);
    RC_ASSERT(delivered);
  }
  return p.result.status == planner::Status::solved;
}

}  // namespace
}  // namespace itplan::test
