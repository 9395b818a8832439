// Schedules where robots must deal with each other: a narrow corridor, an
// idle robot on the way, crossing payloads, two payloads wanting one robot.
#include "support/Planning.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace itplan::test {
namespace {

// A 40 m x 12 m yard split by a wall at x = 19..21 with one corridor of
// `gap` metres at y = 6; round robots of radius 0.5.
std::string corridor_world(double gap, const std::string& robots, const std::string& tasks, long samples = 1200) {
  std::ostringstream s;
  s << "version: 1\nname: corridor\nworld:\n  bounds: [0, 0, 40, 12]\n  default_terrain: land\n  obstacles:\n"
    << "    - polygon: [[19, 0], [21, 0], [21, " << 6 - gap / 2 << "], [19, " << 6 - gap / 2 << "]]\n"
    << "    - polygon: [[19, " << 6 + gap / 2 << "], [21, " << 6 + gap / 2 << "], [21, 12], [19, 12]]\n"
    << "agent_types:\n  cart: {terrain: [land], footprint: {circle: 0.5}, speed: 1.0}\n"
    << "robots:\n"
    << robots << "tasks:\n"
    << tasks << "planner: {samples: " << samples << ", k: 12}\n";
  return s.str();
}

double event_time(const Planned& p, const std::string& task, const std::string& kind) {
  for (const auto& e : p.json["schedule"]["events"])
    if (e["task"] == task && e["event"] == kind) return e["time"];
  ADD_FAILURE() << "no " << kind << " event for " << task;
  return -1;
}

std::string robot_of(const Planned& p, std::size_t task) { return p.json["tasks"][task]["subtasks"][0]["robot"]; }

TEST(Schedule, EveryExampleHasACheckedScheduleAndItsMakespan) {
  for (const char* name : {"river", "field", "lake", "harbour", "tutorial", "river-turning", "ferry-channel"}) {
    const Planned p = plan_scenario(example(name));
    ASSERT_EQ(p.result.status, planner::Status::solved) << name;
    EXPECT_TRUE(p.check.ok()) << name << p.check.str();
    double last_dropoff = 0.0;
    for (std::size_t t = 0; t < p.result.tasks.size(); ++t) {
      // A payload cannot arrive before its plan's cost allows after its pickup.
      const std::string task = p.loaded.scenario.tasks[t].name;
      EXPECT_GE(event_time(p, task, "dropoff") + 1e-9, p.result.tasks[t].cost + event_time(p, task, "pickup")) << name;
      last_dropoff = std::max(last_dropoff, event_time(p, task, "dropoff"));
    }
    EXPECT_DOUBLE_EQ(p.json["schedule"]["makespan"].get<double>(), last_dropoff) << name;
  }
}

TEST(Schedule, TwoPayloadsAcrossTheHarbourShareRobotsAndRunAtOnce) {
  const Planned p = plan_scenario(example("harbour"));
  ASSERT_EQ(p.result.status, planner::Status::solved);
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  // Each payload crosses by its own boat, both under way at the same time.
  EXPECT_NE(p.json["tasks"][0]["subtasks"][1]["robot"], p.json["tasks"][1]["subtasks"][1]["robot"]);
  EXPECT_LT(event_time(p, "westbound", "pickup"), event_time(p, "eastbound", "dropoff"));
  // Planned together, they finish well before one after the other would.
  const double one_after_the_other = p.result.tasks[0].cost + p.result.tasks[1].cost;
  EXPECT_LT(p.json["schedule"]["makespan"].get<double>(), one_after_the_other);
}

// A receiver with time to spare stays where it stands, leaving in time for
// its drive, rather than waiting at the dock (which others may need):
// boat1 is 20 m (at 2 m/s) from its dock, truck1 about 29 s from the other side.
TEST(Schedule, AReceiverWithTimeToSpareLeavesJustInTime) {
  const Planned p = plan_scenario(example("river"));
  ASSERT_EQ(p.result.status, planner::Status::solved);
  const auto& handoff = p.json["schedule"]["events"][1];
  ASSERT_EQ(handoff["to"], "boat1");
  const auto trajectory_of = [&](const std::string& robot) {
    for (const auto& r : p.json["schedule"]["robots"])
      if (r["robot"] == robot) return r["trajectory"];
    ADD_FAILURE() << "no trajectory for " << robot;
    return nlohmann::json::array();
  };
  const nlohmann::json boat = trajectory_of("boat1"), truck = trajectory_of("truck1");
  // [t, x, y, theta]: when the boat first moves, when the truck reaches the dock.
  double leaves = -1.0, arrives = -1.0;
  for (std::size_t k = 1; k < boat.size() && leaves < 0; ++k)
    if (boat[k][1] != boat[k - 1][1] || boat[k][2] != boat[k - 1][2]) leaves = boat[k - 1][0];
  for (std::size_t k = 0; k < truck.size() && arrives < 0; ++k)
    if (truck[k][1].get<double>() >= 43.2 - 1e-9) arrives = truck[k][0];
  // Leaving at once it would wait some 19 s at the dock; it waits where it stands.
  EXPECT_GT(leaves, 10.0);
  // And the payload does not wait for it: the hand-off starts as truck1 arrives.
  EXPECT_NEAR(handoff["time"].get<double>(), arrives, 1e-6);
}

TEST(Schedule, NoPayloadIsPickedUpBeforeItsRelease) {
  // The river's package, released at 40 s: the truck is there long before.
  const Planned now = plan_scenario(example("river"));
  const Planned later = plan_scenario(replaced(example("river"), "radius: 1.0}", "radius: 1.0, release: 40}"));
  ASSERT_EQ(later.result.status, planner::Status::solved);
  EXPECT_TRUE(later.check.ok()) << later.check.str();
  EXPECT_LT(event_time(now, "package", "pickup"), 40.0);
  EXPECT_GE(event_time(later, "package", "pickup"), 40.0);
  EXPECT_EQ(later.json["tasks"][0]["release"], 40.0);
  EXPECT_EQ(now.json["tasks"][0]["release"], 0.0);
  // The auction's estimate and the bound count from the release.
  EXPECT_GE(later.result.tasks[0].estimated_finish, 40.0 + later.result.tasks[0].cost);
  EXPECT_GE(later.result.stats.makespan_bound.value, 40.0);
  EXPECT_GE(later.result.schedule.makespan, later.result.stats.makespan_bound.value);
  // The checker refuses a pickup moved before the release.
  nlohmann::json early = later.json;
  for (auto& e : early["schedule"]["events"])
    if (e["event"] == "pickup") e["time"] = 10.0;
  EXPECT_FALSE(check_plan(later.loaded.scenario, later.loaded.free_spaces, early).ok());
}

TEST(Schedule, RobotsGoingOppositeWaysThroughACorridorTakeTurns) {
  // The corridor is 1.6 m wide: one cart fits (1 m), two cannot pass (2 m).
  const std::string text = corridor_world(1.6,
                                          "  - {name: west, type: cart, start: [10, 6, 0]}\n"
                                          "  - {name: east, type: cart, start: [30, 6, 3.14159]}\n",
                                          "  - {name: eastbound, start: [11, 6], goal: [33, 6]}\n"
                                          "  - {name: westbound, start: [29, 6], goal: [7, 6]}\n");
  const Planned p = plan_scenario(text);
  ASSERT_EQ(p.result.status, planner::Status::solved) << p.result.tasks[0].message << p.result.tasks[1].message;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_EQ(robot_of(p, 0), "west");
  EXPECT_EQ(robot_of(p, 1), "east");
  // They take turns in the corridor (19 <= x <= 21): never both in it, and
  // the second waits for the first, so it finishes later than it would alone.
  const auto in_corridor = [&](const std::string& robot) {
    for (const auto& r : p.json["schedule"]["robots"])
      if (r["robot"] == robot) {
        std::pair<double, double> span{1e300, -1e300};
        const auto& tr = r["trajectory"];
        for (std::size_t i = 1; i < tr.size(); ++i)
          for (int k = 0; k <= 100; ++k) {
            const double f = k / 100.0, x = tr[i - 1][1].get<double>() * (1 - f) + tr[i][1].get<double>() * f;
            const double t = tr[i - 1][0].get<double>() * (1 - f) + tr[i][0].get<double>() * f;
            if (x >= 19.0 - 0.5 && x <= 21.0 + 0.5) span = {std::min(span.first, t), std::max(span.second, t)};
          }
        return span;
      }
    return std::pair<double, double>{0, 0};
  };
  const auto west = in_corridor("west"), east = in_corridor("east");
  EXPECT_TRUE(west.second < east.first || east.second < west.first)
      << "west in it " << west.first << ".." << west.second << ", east " << east.first << ".." << east.second;
  const double alone = p.result.tasks[0].cost + p.result.tasks[1].cost;
  EXPECT_GT(event_time(p, "westbound", "dropoff"), p.result.tasks[1].cost + 1.0);
  EXPECT_LT(event_time(p, "westbound", "pickup"), alone);
}

// A channel 14 m wide and two boats 4 m long carrying payloads past each
// other, head on along its middle, where both planned paths run.
std::string head_on_channel(bool detours) {
  std::ostringstream s;
  s << "version: 1\nname: channel\nworld:\n  bounds: [0, 0, 80, 14]\n  default_terrain: water\n"
    << "agent_types:\n  boat: {terrain: [water], footprint: {box: [4.0, 1.6]}, speed: 2.0}\n"
    << "robots:\n  - {name: westboat, type: boat, start: [4, 7, 0]}\n"
    << "  - {name: eastboat, type: boat, start: [76, 7, 3.14159]}\n"
    << "tasks:\n  - {name: eastward, start: [8, 7], goal: [60, 7]}\n"
    << "  - {name: westward, start: [72, 7], goal: [20, 7]}\n"
    << "planner: {samples: 800, k: 12, detours: " << (detours ? "true" : "false") << "}\n";
  return s.str();
}

TEST(Schedule, BoatsMeetingHeadOnInAChannelPassEachOther) {
  const Planned kept = plan_scenario(head_on_channel(false));
  const Planned passing = plan_scenario(head_on_channel(true));
  ASSERT_EQ(kept.result.status, planner::Status::solved);
  ASSERT_EQ(passing.result.status, planner::Status::solved);
  EXPECT_TRUE(kept.check.ok()) << kept.check.str();
  EXPECT_TRUE(passing.check.ok()) << passing.check.str();
  // Kept to their paths, one boat waits until the other is through; planned
  // in time, one goes round the other and both are under way at once.
  const double bound = passing.result.stats.makespan_bound.value;
  EXPECT_GT(kept.result.schedule.makespan, 1.6 * bound);
  EXPECT_LT(passing.result.schedule.makespan, 1.25 * bound);
  EXPECT_LT(passing.result.schedule.makespan, 0.7 * kept.result.schedule.makespan);
  // The detour is what plan.json says was carried: its path, its duration
  // (the driven motions) and the planned one beside it, the task's cost their sum.
  int rerouted = 0;
  for (const auto& task : passing.json["tasks"]) {
    double cost = 0.0;
    for (const auto& sub : task["subtasks"]) {
      cost += sub["duration"].get<double>();
      if (!sub.contains("planned_duration")) continue;
      ++rerouted;
      EXPECT_GT(sub["duration"].get<double>(), sub["planned_duration"].get<double>());
    }
    EXPECT_NEAR(task["cost"].get<double>(), cost, 1e-9);
  }
  EXPECT_GE(rerouted, 1);
  for (const auto& task : kept.json["tasks"])
    for (const auto& sub : task["subtasks"]) EXPECT_FALSE(sub.contains("planned_duration"));
}

TEST(Schedule, AnIdleRobotOnTheWayGivesWay) {
  // The paper's open field: the idle truck stands on the task's shortest path.
  const Planned p = plan_scenario(example("field"));
  ASSERT_EQ(p.result.status, planner::Status::solved);
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  ASSERT_EQ(p.result.tasks[0].subtasks.size(), 1u);
  EXPECT_GE(p.json["stats"]["give_ways"].get<int>(), 1);
  const auto& truck2 = p.result.schedule.robots[1];
  const auto& start = p.loaded.scenario.robots[1].start;
  EXPECT_GT(std::hypot(truck2.end_pose().x - start.x, truck2.end_pose().y - start.y), 1.0);
}

TEST(Schedule, AnIdleRobotThatCannotGiveWayLeavesTheTaskUnscheduledAndSaysWhy) {
  // A strip one cart wide: the idle cart cannot get out of the way, not even
  // past the goal, which lies at the strip's end.
  std::ostringstream s;
  s << "version: 1\nname: strip\nworld:\n  bounds: [0, 0, 30, 1.5]\n  default_terrain: land\n"
    << "agent_types:\n  cart: {terrain: [land], footprint: {circle: 0.5}, speed: 1.0}\n"
    << "robots:\n  - {name: carrier, type: cart, start: [1, 0.75, 0]}\n"
    << "  - {name: idler, type: cart, start: [15, 0.75, 0]}\n"
    << "tasks:\n  - {name: crate, start: [1.2, 0.75], goal: [29.3, 0.75], radius: 0.5}\n"
    << "planner: {samples: 400, k: 12}\n";
  const Planned p = plan_scenario(s.str());
  // A flow and a robot exist: not proven infeasible, only not scheduled.
  ASSERT_EQ(p.result.status, planner::Status::unscheduled);
  EXPECT_EQ(p.result.tasks[0].status, planner::Status::unscheduled);
  EXPECT_EQ(p.json["status"], "unscheduled");
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  const std::string& why = p.result.tasks[0].message;
  EXPECT_NE(why.find("no collision-free schedule"), std::string::npos) << why;
  EXPECT_NE(why.find("idler stands in the way of robot carrier"), std::string::npos) << why;
  EXPECT_TRUE(p.json["schedule"]["events"].empty());
}

TEST(Schedule, CrossingPayloadsAreCarriedAtTheSameTimeWithoutCollision) {
  std::ostringstream s;
  s << "version: 1\nname: crossing\nworld:\n  bounds: [0, 0, 50, 50]\n  default_terrain: land\n"
    << "agent_types:\n  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}\n"
    << "robots:\n  - {name: a, type: truck, start: [8, 25, 0]}\n  - {name: b, type: truck, start: [25, 8, 1.5708]}\n"
    << "tasks:\n  - {name: across, start: [10, 25], goal: [40, 25]}\n"
    << "  - {name: up, start: [25, 10], goal: [25, 40]}\n"
    << "planner: {samples: 600}\n";
  const Planned p = plan_scenario(s.str());
  ASSERT_EQ(p.result.status, planner::Status::solved);
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_NE(robot_of(p, 0), robot_of(p, 1));
  EXPECT_LT(event_time(p, "up", "pickup"), event_time(p, "across", "dropoff"));
}

TEST(Schedule, TheSecondPayloadGoesToTheRobotThatDeliversItFirst) {
  // Both payloads lie next to truck a; b is farther away but free, so the
  // second goes to b and the two are carried at the same time.
  const auto scenario = [](bool with_b) {
    std::ostringstream s;
    s << "version: 1\nname: shared\nworld:\n  bounds: [0, 0, 80, 50]\n  default_terrain: land\n"
      << "agent_types:\n  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}\n"
      << "robots:\n  - {name: a, type: truck, start: [10, 25, 0]}\n";
    if (with_b) s << "  - {name: b, type: truck, start: [40, 40, 3.14159]}\n";
    s << "tasks:\n  - {name: first, start: [12, 25], goal: [35, 25]}\n"
      << "  - {name: second, start: [12, 30], goal: [35, 30]}\n"
      << "planner: {samples: 500}\n";
    return s.str();
  };
  const Planned both = plan_scenario(scenario(true));
  const Planned alone = plan_scenario(scenario(false));
  ASSERT_EQ(both.result.status, planner::Status::solved);
  ASSERT_EQ(alone.result.status, planner::Status::solved);
  EXPECT_TRUE(both.check.ok()) << both.check.str();
  EXPECT_TRUE(alone.check.ok()) << alone.check.str();
  EXPECT_EQ(robot_of(both, 0), "a");
  EXPECT_EQ(robot_of(both, 1), "b");
  EXPECT_LT(both.json["schedule"]["makespan"].get<double>(), alone.json["schedule"]["makespan"].get<double>());
}

TEST(Schedule, TheCheckerRejectsTamperedSchedules) {
  const Planned river = plan_scenario(example("river"));
  const Planned field = plan_scenario(example("field"));
  ASSERT_TRUE(river.check.ok() && field.check.ok());
  const auto rejects = [&](const Planned& p, nlohmann::json plan, const std::string& problem) {
    const CheckReport r = check_plan(p.loaded.scenario, p.loaded.free_spaces, plan);
    EXPECT_NE(r.str().find(problem), std::string::npos) << "expected '" << problem << "' in:" << r.str();
  };
  nlohmann::json late = river.json;
  late["schedule"]["robots"][0]["trajectory"][0][0] = 0.5;
  rejects(river, late, "does not start at its start at t = 0");
  nlohmann::json fast = river.json;
  for (auto& p : fast["schedule"]["robots"][0]["trajectory"]) p[0] = p[0].get<double>() * 0.5;
  rejects(river, fast, "faster than its speed");
  nlohmann::json thief = river.json;
  for (auto& e : thief["schedule"]["events"])
    if (e["event"] == "handoff" && e["to"] == "truck2") e["robot"] = "truck1";
  rejects(river, thief, "hands on a payload it does not hold");
  nlohmann::json no_wait = river.json;
  for (auto& e : no_wait["schedule"]["events"])
    if (e["event"] == "dropoff") e["time"] = e["time"].get<double>() + 1.0;
  rejects(river, no_wait, "makespan is not the last dropoff");
  // Without its trajectory, the truck that gave way stands on the field's path.
  nlohmann::json stays = field.json;
  stays["schedule"]["robots"].erase(1);
  rejects(field, stays, "truck1 and truck2 overlap");
}

TEST(Schedule, TimeLimitStopsPlanningWithATimeoutStatus) {
  const auto loaded = io::load_scenario_text(example("river"), "river.yaml");
  planner::Planner planner(loaded.scenario, loaded.free_spaces, 7);
  EXPECT_EQ(planner.build(core::StopCondition::after(0.0)), planner::Status::timeout);
  EXPECT_FALSE(planner.built());
  EXPECT_THROW(planner.plan(), UsageError);
  // Built in time, then out of time while planning.
  ASSERT_EQ(planner.build(), planner::Status::solved);
  const planner::PlanResult late = planner.plan({.stop = core::StopCondition::after(0.0)});
  EXPECT_EQ(late.status, planner::Status::timeout);
  EXPECT_EQ(late.tasks[0].status, planner::Status::timeout);
  const auto json = nlohmann::json::parse(io::plan_json(loaded.scenario, late, 7));
  EXPECT_EQ(json["status"], "timeout");
  EXPECT_TRUE(check_plan(loaded.scenario, loaded.free_spaces, json).ok());
}

}  // namespace
}  // namespace itplan::test
