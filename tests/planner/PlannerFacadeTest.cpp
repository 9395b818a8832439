// The library's front door: build once, answer many queries, forget one.
#include "support/Planning.hpp"

#include <itplan/Error.hpp>
#include <itplan/planner/Planner.hpp>

#include <gtest/gtest.h>

#include <future>
#include <thread>

namespace itplan::test {
namespace {

scenario::Scenario river_in_code() { return io::load_scenario_text(example("river"), "river.yaml").scenario; }

nlohmann::json as_json(const planner::Planner& p, const planner::PlanResult& r) {
  return nlohmann::json::parse(io::plan_json(p.scenario(), r, 7));
}

TEST(PlannerFacade, BuildOnceAnswerManyQueriesEachChecked) {
  planner::Planner planner(river_in_code(), 7);
  EXPECT_THROW(planner.plan(), UsageError);
  ASSERT_EQ(planner.build(), planner::Status::solved);
  const std::size_t built_vertices = planner.roadmap().num_vertices();

  const planner::PlanResult own = planner.plan();
  ASSERT_EQ(own.status, planner::Status::solved);
  EXPECT_TRUE(check_plan(planner.scenario(), planner.free_spaces(), as_json(planner, own)).ok());

  // Two payloads the other way, then the first query again: the same plan.
  const planner::PlanResult other =
      planner.plan({.tasks = {{"west", {95, 20}, {5, 20}, 1.0}, {"east", {5, 40}, {95, 40}, 1.0}}});
  ASSERT_EQ(other.status, planner::Status::solved);
  ASSERT_EQ(other.tasks.size(), 2u);
  // The checker reads the tasks from the scenario: give it the query's.
  scenario::Scenario queried = planner.scenario();
  queried.tasks = other.queried;
  const CheckReport report = check_plan(queried, planner.free_spaces(), as_json(planner, other));
  EXPECT_TRUE(report.ok()) << report.str();
  // The first query again: as good as the first time. (Ties between equally
  // good poses may fall otherwise, since the roadmap now knows more verdicts.)
  const planner::PlanResult again = planner.plan({.tasks = river_in_code().tasks});
  ASSERT_EQ(again.status, planner::Status::solved);
  EXPECT_NEAR(again.tasks[0].cost, own.tasks[0].cost, 1e-9);
  EXPECT_NEAR(again.schedule.makespan, own.schedule.makespan, 1e-9);
  EXPECT_LT(again.stats.edge_checks, own.stats.edge_checks);  // verdicts learnt are kept

  // Forgetting takes the task nodes out and keeps the roadmap.
  EXPECT_GT(planner.roadmap().num_vertices(), built_vertices);
  planner.forget();
  EXPECT_EQ(planner.roadmap().num_vertices(), built_vertices);
}

TEST(PlannerFacade, RejectsBadScenariosAndBadQueries) {
  scenario::Scenario s = river_in_code();
  s.robots[0].start = {-5, -5, 0};
  try {
    planner::Planner bad(s, 7);
    FAIL() << "a robot outside the world was accepted";
  } catch (const scenario::InvalidScenario& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems()[0].path, "robots[0].start");
  }
  planner::Planner planner(river_in_code(), 7);
  ASSERT_EQ(planner.build(), planner::Status::solved);
  // Tasks the scenario's rules reject, at their key paths, as one family.
  auto problem_of = [&](const planner::PlanRequest& request) -> std::string {
    try {
      planner.plan(request);
    } catch (const scenario::InvalidScenario& e) {
      EXPECT_FALSE(e.problems().empty());
      return e.problems().empty() ? "" : e.problems()[0].path;
    }
    return "accepted";
  };
  EXPECT_EQ(problem_of({.tasks = {{"far", {5, 30}, {500, 30}, 1.0}}}), "tasks[0].goal");
  EXPECT_EQ(problem_of({.tasks = {{"a", {5, 30}, {95, 30}, 1.0}, {"a", {5, 30}, {95, 30}, 1.0}}}), "tasks[1].name");
  EXPECT_EQ(problem_of({.tasks = {{"flat", {5, 30}, {95, 30}, 0.0}}}), "tasks[0].radius");
  EXPECT_THROW(planner.plan({.tasks = {{"flat", {5, 30}, {95, 30}, 0.0}}}), InputError);
  // A query out of time says so.
  EXPECT_EQ(planner.plan({.tasks = {}, .time_limit_s = 1e-9}).status, planner::Status::timeout);
}

// plan.json without the timings, which differ from run to run.
std::string untimed_plan(const planner::Planner& p, const planner::PlanResult& r) {
  nlohmann::json j = as_json(p, r);
  for (auto& [key, value] : j["stats"].items())
    if (key.ends_with("_s")) value = 0;
  return j.dump();
}

TEST(PlannerFacade, AMovedPlannerPlansAsTheOneItWas) {
  planner::Planner reference(river_in_code(), 7);
  ASSERT_EQ(reference.build(), planner::Status::solved);
  const std::string expected = untimed_plan(reference, reference.plan());

  planner::Planner built(river_in_code(), 7);
  ASSERT_EQ(built.build(), planner::Status::solved);
  planner::Planner moved(std::move(built));
  EXPECT_EQ(untimed_plan(moved, moved.plan()), expected);
  // The moved-from planner holds nothing to plan with, and says so.
  EXPECT_FALSE(built.built());  // NOLINT(bugprone-use-after-move): what a move leaves is the point
  EXPECT_THROW(built.plan(), UsageError);

  // Moved again, into a vector that then grows and moves its elements.
  std::vector<planner::Planner> planners;
  planners.push_back(std::move(moved));
  planners.push_back(planner::Planner(river_in_code(), 7));
  planners.push_back(planner::Planner(river_in_code(), 7));
  // Its second query: as the reference's second (which knows more verdicts than its first).
  EXPECT_EQ(untimed_plan(planners[0], planners[0].plan()), untimed_plan(reference, reference.plan()));
  // Moved before it was built: builds and plans the same.
  ASSERT_EQ(planners[2].build(), planner::Status::solved);
  EXPECT_EQ(untimed_plan(planners[2], planners[2].plan()), expected);
}

TEST(PlannerFacade, AQueryLeavesTheScenarioAsItWas) {
  planner::Planner planner(river_in_code(), 7);
  ASSERT_EQ(planner.build(), planner::Status::solved);
  const std::vector<scenario::Task> own = planner.scenario().tasks;
  const planner::PlanResult other = planner.plan({.tasks = {{"west", {95, 20}, {5, 20}, 1.0}}});
  ASSERT_EQ(other.status, planner::Status::solved);
  ASSERT_EQ(planner.scenario().tasks.size(), own.size());
  EXPECT_EQ(planner.scenario().tasks[0].name, own[0].name);
  // The result names what it planned; plan.json names the query's task.
  ASSERT_EQ(other.queried.size(), 1u);
  EXPECT_EQ(other.queried[0].name, "west");
  EXPECT_EQ(as_json(planner, other)["tasks"][0]["task"], "west");
  EXPECT_EQ(as_json(planner, other)["schedule"]["events"][0]["task"], "west");
}

TEST(PlannerFacade, ACallerCancelsFromAnotherThread) {
  // Cancelled before it starts: nothing is built, and the status says why.
  core::CancelToken early;
  early.cancel();
  planner::Planner planner(river_in_code(), 7);
  EXPECT_EQ(planner.build(core::StopCondition().cancelled_by(early)), planner::Status::cancelled);
  ASSERT_EQ(planner.build(), planner::Status::solved);
  const planner::PlanResult r = planner.plan({.stop = core::StopCondition().cancelled_by(early)});
  EXPECT_EQ(r.status, planner::Status::cancelled);
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_EQ(r.tasks[0].status, planner::Status::cancelled);
  EXPECT_NE(r.tasks[0].message.find("cancelled"), std::string::npos);

  // A build of minutes, cancelled from another thread while it runs.
  scenario::Scenario big = river_in_code();
  big.planner.prm.samples = 1'000'000;
  big.planner.prm.k = 10;
  planner::Planner slow(std::move(big), 7);
  core::CancelToken token;
  auto building = std::async(std::launch::async, [&] { return slow.build(core::StopCondition().cancelled_by(token)); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  token.cancel();
  ASSERT_EQ(building.wait_for(std::chrono::seconds(60)), std::future_status::ready)
      << "cancelling did not stop the build";
  EXPECT_EQ(building.get(), planner::Status::cancelled);
  EXPECT_FALSE(slow.built());
}

TEST(PlannerFacade, EveryErrorIsAnItplanError) {
  scenario::Scenario s = river_in_code();
  s.agent_types[0].speed = -1;
  EXPECT_THROW(planner::Planner(s, 7), Error);
  scenario::Scenario unresolved = river_in_code();
  unresolved.placements[0].pose.reset();
  unresolved.placements[0].automatic = templates::AutoPlacement{1, {"land", "water"}};
  auto loaded = io::load_scenario_text(example("river"), "river.yaml");
  EXPECT_THROW(planner::Planner(unresolved, std::move(loaded.free_spaces), 7), UsageError);
  EXPECT_THROW(io::load_scenario_text("version: 2", "bad.yaml"), Error);
}

}  // namespace
}  // namespace itplan::test
