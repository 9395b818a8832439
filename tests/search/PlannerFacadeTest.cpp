// The library's front door: build once, answer many queries, forget one.
#include "support/Planning.hpp"

#include <itplan/search/Planner.hpp>

#include <gtest/gtest.h>

namespace itplan::test {
namespace {

search::Scenario river_in_code() {
  return io::load_scenario_text(example("river"), "river.yaml").scenario;
}

nlohmann::json as_json(const search::Planner& p, const search::PlanResult& r) {
  return nlohmann::json::parse(io::plan_json(p.scenario(), r, 7));
}

TEST(PlannerFacade, BuildOnceAnswerManyQueriesEachChecked) {
  search::Planner planner(river_in_code(), 7);
  EXPECT_THROW(planner.plan(), std::logic_error);
  ASSERT_EQ(planner.build(), search::Status::solved);
  const std::size_t built_vertices = planner.roadmap().num_vertices();

  const search::PlanResult own = planner.plan();
  ASSERT_EQ(own.status, search::Status::solved);
  EXPECT_TRUE(check_plan(planner.scenario(), planner.free_spaces(), as_json(planner, own)).ok());

  // Two payloads the other way, then the first query again: the same plan.
  const search::PlanResult other = planner.plan({.tasks = {{"west", {95, 20}, {5, 20}, 1.0}, {"east", {5, 40}, {95, 40}, 1.0}}});
  ASSERT_EQ(other.status, search::Status::solved);
  ASSERT_EQ(other.tasks.size(), 2u);
  const CheckReport report = check_plan(planner.scenario(), planner.free_spaces(), as_json(planner, other));
  EXPECT_TRUE(report.ok()) << report.str();
  // The first query again: as good as the first time. (Ties between equally
  // good poses may fall otherwise, since the roadmap now knows more verdicts.)
  const search::PlanResult again = planner.plan({.tasks = river_in_code().tasks});
  ASSERT_EQ(again.status, search::Status::solved);
  EXPECT_NEAR(again.tasks[0].cost, own.tasks[0].cost, 1e-9);
  EXPECT_NEAR(again.schedule.makespan, own.schedule.makespan, 1e-9);
  EXPECT_LT(again.stats.edge_checks, own.stats.edge_checks);  // verdicts learnt are kept

  // Forgetting takes the task nodes out and keeps the roadmap.
  EXPECT_GT(planner.roadmap().num_vertices(), built_vertices);
  planner.forget();
  EXPECT_EQ(planner.roadmap().num_vertices(), built_vertices);
}

TEST(PlannerFacade, RejectsBadScenariosAndBadQueries) {
  search::Scenario s = river_in_code();
  s.robots[0].start = {-5, -5, 0};
  try {
    search::Planner bad(s, 7);
    FAIL() << "a robot outside the world was accepted";
  } catch (const search::InvalidScenario& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems()[0].path, "robots[0].start");
  }
  search::Planner planner(river_in_code(), 7);
  ASSERT_EQ(planner.build(), search::Status::solved);
  EXPECT_THROW(planner.plan({.tasks = {{"far", {5, 30}, {500, 30}, 1.0}}}), std::invalid_argument);
  EXPECT_THROW(planner.plan({.tasks = {{"a", {5, 30}, {95, 30}, 1.0}, {"a", {5, 30}, {95, 30}, 1.0}}}),
               std::invalid_argument);
  EXPECT_THROW(planner.plan({.tasks = {{"flat", {5, 30}, {95, 30}, 0.0}}}), std::invalid_argument);
  // A query out of time says so.
  EXPECT_EQ(planner.plan({.tasks = {}, .time_limit_s = 1e-9}).status, search::Status::timeout);
}

}  // namespace
}  // namespace itplan::test
