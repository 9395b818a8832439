// The FFRob baseline (--method tmp) end to end on the paper's experiments:
// its plans go through the same independent checker as ours, and on the same
// roadmap its task flow can never cost less than the one search of the
// combined roadmap finds.
#include "support/Planning.hpp"

#include <itplan/geometry/FootprintDistance.hpp>
#include <itplan/geometry/Motion.hpp>

#include <gtest/gtest.h>

namespace itplan::test {
namespace {

using Types = std::vector<std::string>;
constexpr auto kTmp = planner::Method::ffrob;

TEST(FfrobPlanner, RiverIsCrossedByBoatWithTwoHandoffsAndManyMotionQueries) {
  const Planned p = plan_scenario(example("river"), 7, kTmp);
  ASSERT_EQ(p.result.status, planner::Status::solved) << p.result.tasks[0].message;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_EQ(p.types(), (Types{"truck", "boat", "truck"}));
  EXPECT_EQ(p.json["method"], "tmp");
  // At least one query per MoveRobot in its plan: truck1 to the pickup and the
  // dock, the boat to both docks, truck2 to the far dock and the goal.
  EXPECT_GE(p.json["stats"]["motion_queries"].get<int>(), 6);
  EXPECT_GT(p.json["stats"]["tmp"]["states_evaluated"].get<int>(), 6);
  const Planned it = plan_scenario(example("river"), 7);
  EXPECT_EQ(it.json["method"], "it");
  EXPECT_FALSE(it.json["stats"].contains("tmp"));
  EXPECT_EQ(it.json["stats"]["motion_queries"], 1);
}

TEST(FfrobPlanner, EveryExampleIsSolvedAndNeverCheaperThanTheCombinedRoadmapSearch) {
  for (const char* name : {"river", "field", "lake", "harbour", "tutorial", "river-turning"}) {
    for (const std::uint64_t seed : {3u, 7u}) {
      const Planned tmp = plan_scenario(example(name), seed, kTmp);
      const Planned it = plan_scenario(example(name), seed);
      ASSERT_EQ(tmp.result.status, planner::Status::solved) << name << " seed " << seed;
      EXPECT_TRUE(tmp.check.ok()) << name << tmp.check.str();
      // The first task sees the same roadmap in both; IT's search is optimal on
      // it (and its smoothed paths quicker still).
      EXPECT_GE(tmp.result.tasks[0].cost, it.result.tasks[0].roadmap_cost - 1e-9) << name << " seed " << seed;
      EXPECT_LE(planned_cost(it.result.tasks[0]), it.result.tasks[0].roadmap_cost + 1e-9) << name << " seed " << seed;
    }
  }
}

TEST(FfrobPlanner, LearnsThatTheRiverSplitsTheTrucksRoadmap) {
  // The lazy truck layer has unchecked edges across the river, so at first the
  // relaxed plans send truck1 straight to the goal. After the first failed
  // query the components show every such move impossible; before they did,
  // seed 11 wandered through 109 queries to a flow of twice the cost.
  for (std::uint64_t seed = 7; seed < 27; ++seed) {
    const Planned tmp = plan_scenario(example("river"), seed, kTmp);
    const Planned it = plan_scenario(example("river"), seed);
    ASSERT_EQ(tmp.result.status, planner::Status::solved) << seed;
    // Both as searched: the baseline's paths are not smoothed.
    EXPECT_LE(tmp.result.tasks[0].cost, 1.02 * it.result.tasks[0].roadmap_cost) << seed;
    EXPECT_LE(tmp.result.stats.motion_queries, 20) << seed;
    if (seed == 11) {
      EXPECT_GT(tmp.result.stats.ffrob.impossible_moves, 0);
    }
  }
}

TEST(FfrobPlanner, LakeIsDrivenAroundByOneTruckAsThePaperReports) {
  // FF counts actions, not seconds: one truck's four actions beat the seven of a
  // hand-off chain, although the chain is faster (Section V-B2).
  const Planned tmp = plan_scenario(example("lake"), 7, kTmp);
  const Planned it = plan_scenario(example("lake"), 7);
  ASSERT_EQ(tmp.result.status, planner::Status::solved);
  EXPECT_EQ(tmp.types(), (Types{"truck"}));
  EXPECT_EQ(it.types(), (Types{"truck", "boat", "truck"}));
  EXPECT_GT(tmp.result.schedule.makespan, it.result.schedule.makespan);
}

TEST(FfrobPlanner, SameSeedSamePlanApartFromTimes) {
  auto without_times = [](nlohmann::json j) {
    for (const char* k : {"preprocessing_s", "planning_s", "templates_s", "roadmaps_s", "search_s", "auction_s",
                          "smoothing_s", "schedule_s"})
      j["stats"].erase(k);
    return j.dump();
  };
  const Planned a = plan_scenario(example("harbour"), 5, kTmp);
  const Planned b = plan_scenario(example("harbour"), 5, kTmp);
  EXPECT_EQ(without_times(a.json), without_times(b.json));
}

TEST(FfrobPlanner, RiverWithoutBoatIsProvedInfeasible) {
  const std::string text = replaced(example("river"), "  - {name: boat1,  type: boat,  start: [50, 50, 1.5708]}\n", "");
  const Planned p = plan_scenario(text, 7, kTmp);
  EXPECT_EQ(p.result.status, planner::Status::infeasible);
  EXPECT_TRUE(p.json["tasks"][0]["subtasks"].empty());
  EXPECT_NE(p.result.tasks[0].message.find("proved that no sequence"), std::string::npos) << p.result.tasks[0].message;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
}

TEST(FfrobPlanner, NobodyDrivesOntoARobotStandingAtThePickup) {
  // truck2 parked on the task start: every pickup pose touches it, so truck1
  // may drive onto none and truck2 carries the payload itself.
  const std::string text = replaced(example("field"), "start: [92, 30, 3.14159]", "start: [5, 30, 0]");
  const Planned p = plan_scenario(text, 7, kTmp);
  ASSERT_EQ(p.result.status, planner::Status::solved) << p.result.tasks[0].message;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_EQ(p.json["tasks"][0]["subtasks"][0]["robot"], "truck2");
}

TEST(FfrobPlanner, CarriesAroundARobotStandingInTheWay) {
  // truck2 waits halfway on the straight line: FFRob's MoveRobot treats it as an
  // obstacle, so truck1's carried path never touches it and nobody gives way.
  const std::string text = replaced(example("field"), "start: [92, 30, 3.14159]", "start: [50, 30, 1.5708]");
  const Planned p = plan_scenario(text, 7, kTmp);
  ASSERT_EQ(p.result.status, planner::Status::solved) << p.result.tasks[0].message;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  const auto& s = p.loaded.scenario;
  const geometry::AgentType& truck = s.agent_types[0];
  const geometry::Pose2 standing = s.robots[1].start;
  for (const auto& sub : p.result.tasks[0].subtasks) {
    if (sub.robot != 0) continue;
    for (std::size_t k = 1; k < sub.path.size(); ++k)
      for (int i = 0; i <= 20; ++i)
        EXPECT_GT(
            geometry::footprint_distance(truck.footprint, geometry::interpolate(sub.path[k - 1], sub.path[k], i / 20.0),
                                         truck.footprint, standing),
            0.0);
  }
  EXPECT_EQ(p.json["stats"]["give_ways"], 0);
}

TEST(FfrobPlanner, TimesOutLikeThePlanner) {
  io::LoadedScenario loaded = io::load_scenario_text(example("river"), "river.yaml");
  planner::Planner planner(loaded.scenario, loaded.free_spaces, 7);
  ASSERT_EQ(planner.build(), planner::Status::solved);
  const planner::PlanResult r = planner.plan({.method = kTmp, .stop = core::StopCondition::after(0)});
  EXPECT_EQ(r.status, planner::Status::timeout);
  EXPECT_EQ(r.tasks.at(0).status, planner::Status::timeout);
}

}  // namespace
}  // namespace itplan::test
