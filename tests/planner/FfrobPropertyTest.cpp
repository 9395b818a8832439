// Properties of the FFRob baseline over randomised worlds.
#include "support/Planning.hpp"
#include "support/RandomWorlds.hpp"
#include "support/SolvedCases.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

namespace itplan::test {
namespace {

bool search_failure(const std::string& message) { return message.find("task-and-motion planner") != std::string::npos; }

RC_SOLVED_PROP(FfrobProperties, OnARandomRiverItSolvesWhatTheCombinedSearchSolvesNeverCheaper) {
  const std::string text = random_river();
  RC_LOG() << text;
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000);
  const Planned tmp = plan_scenario(text, seed, planner::Method::ffrob);
  const Planned it = plan_scenario(text, seed);
  if (!tmp.check.ok()) RC_FAIL(tmp.check.str());
  RC_TAG(tmp.json["status"].get<std::string>(), tmp.result.stats.ffrob.hill_climbing_failures ? "best-first" : "");
  if (it.result.status == planner::Status::solved) {
    // FFRob is complete on the same key configurations: only the schedule may still fail.
    RC_ASSERT(!search_failure(tmp.result.tasks[0].message));
    if (tmp.result.status == planner::Status::solved)
      RC_ASSERT(tmp.result.tasks[0].cost >= it.result.tasks[0].cost - 1e-9);
  }
  return tmp.result.status == planner::Status::solved;
}

RC_SOLVED_PROP(FfrobProperties, EveryScheduleInARandomYardPassesTheChecker) {
  const std::string text = random_yard();
  RC_LOG() << text;
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000);
  const Planned p = plan_scenario(text, seed, planner::Method::ffrob);
  if (!p.check.ok()) RC_FAIL(p.check.str());
  // Tasks after the first start from where the earlier ones left the robots,
  // which differs between the methods; only the first is comparable.
  const Planned it = plan_scenario(text, seed);
  const bool first_it = it.result.tasks[0].status == planner::Status::solved;
  const bool first_tmp = p.result.tasks[0].status == planner::Status::solved;
  RC_TAG(p.json["status"].get<std::string>(), first_it == first_tmp ? "first task alike" : "first task differs");
  if (first_it) RC_ASSERT(!search_failure(p.result.tasks[0].message));
  return first_tmp;
}

}  // namespace
}  // namespace itplan::test
