// The coordinator (planner/Coordinator.hpp) through the planner: where the query's order of
// tasks fails, another order is tried, and where no order helps, another
// robot; fleets of fifty and more robots are scheduled and pass the
// independent checker; robots in a crowded channel give way. (A blocked task
// is unscheduled: tests/schedule/ScheduleTest.cpp.)
#include "support/FleetWorld.hpp"
#include "support/PlanJson.hpp"
#include "support/Planning.hpp"

#include <itplan/io/ScenarioWriter.hpp>

#include <gtest/gtest.h>

#include <sstream>

namespace itplan::test {
namespace {

// A strip one cart wide, 30 m long, a cart at each end.
std::string strip(const std::string& tasks) {
  return "version: 1\nname: strip\nworld:\n  bounds: [0, 0, 30, 1.5]\n  default_terrain: land\n"
         "agent_types:\n  cart: {terrain: [land], footprint: {circle: 0.5}, speed: 1.0}\n"
         "robots:\n  - {name: a, type: cart, start: [1, 0.75, 0]}\n  - {name: b, type: cart, start: [29, 0.75, 0]}\n"
         "tasks:\n" +
         tasks + "planner: {samples: 400, k: 12}\n";
}

TEST(Coordinator, WhereTheQuerysOrderFailsAnotherOrderSchedulesEveryTask) {
  // In the query's order, b carries `west` from 20 to 5 and then stands
  // between a and `east`, with nowhere to go on the strip. Given priority,
  // `east` goes first: b fetches it from 25 to the far end, then `west`.
  const Planned p =
      plan_scenario(strip("  - {name: west, start: [20, 0.75], goal: [5, 0.75], radius: 0.5}\n"
                          "  - {name: east, start: [25, 0.75], goal: [29.3, 0.75], radius: 0.5}\n"));
  ASSERT_EQ(p.result.status, planner::Status::solved) << p.result.tasks[1].message;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_GE(p.result.stats.schedule.reorders, 1);
  EXPECT_EQ(p.json["stats"]["reorders"], p.result.stats.schedule.reorders);
  // plan.json keeps the query's order of tasks; the schedule runs `east` first.
  EXPECT_EQ(p.json["tasks"][0]["task"], "west");
  double east_drop = -1, west_pick = -1;
  for (const auto& e : p.json["schedule"]["events"]) {
    if (e["task"] == "east" && e["event"] == "dropoff") east_drop = e["time"];
    if (e["task"] == "west" && e["event"] == "pickup") west_pick = e["time"];
  }
  EXPECT_GT(west_pick, 0);
  EXPECT_LT(east_drop, west_pick);
}

TEST(Coordinator, WhenTheAuctionsRobotCannotGetThroughAnotherCarriesThePayload) {
  // Both payloads go to the east end. The auction gives `one` to a, the
  // nearer, but b stands at the end with nowhere to go; b stands at its
  // start, so it is auctioned again without a, and b carries both, one after
  // the other.
  const Planned p =
      plan_scenario(strip("  - {name: one, start: [10, 0.75], goal: [29.3, 0.75], radius: 0.5}\n"
                          "  - {name: two, start: [12, 0.75], goal: [29.3, 0.75], radius: 0.5}\n"));
  ASSERT_EQ(p.result.status, planner::Status::solved) << p.result.tasks[0].message;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  for (const auto& t : p.json["tasks"]) EXPECT_EQ(t["subtasks"][0]["robot"], "b");
}

TEST(Coordinator, IdleRobotsInACrowdedChannelGiveWay) {
  // A channel 3 m wide and 40 m long with a bay at each side of its middle;
  // four idle carts stand along it, and a payload goes from end to end.
  std::ostringstream s;
  s << "version: 1\nname: channel\nworld:\n  bounds: [0, 0, 40, 21]\n  default_terrain: land\n  obstacles:\n"
    << "    - polygon: [[0, 0], [15, 0], [15, 9], [0, 9]]\n    - polygon: [[25, 0], [40, 0], [40, 9], [25, 9]]\n"
    << "    - polygon: [[0, 12], [15, 12], [15, 21], [0, 21]]\n"
    << "    - polygon: [[25, 12], [40, 12], [40, 21], [25, 21]]\n"
    << "agent_types:\n  cart: {terrain: [land], footprint: {circle: 0.5}, speed: 1.0}\n"
    << "robots:\n  - {name: carrier, type: cart, start: [1, 10.5, 0]}\n"
    << "  - {name: idle1, type: cart, start: [6, 10.5, 0]}\n  - {name: idle2, type: cart, start: [11, 10.5, 0]}\n"
    << "  - {name: idle3, type: cart, start: [29, 10.5, 0]}\n  - {name: idle4, type: cart, start: [34, 10.5, 0]}\n"
    << "tasks:\n  - {name: through, start: [2, 10.5], goal: [38, 10.5], radius: 0.5}\n"
    << "planner: {samples: 1500, k: 12}\n";
  const Planned p = plan_scenario(s.str());
  ASSERT_EQ(p.result.status, planner::Status::solved) << p.result.tasks[0].message;
  EXPECT_TRUE(p.check.ok()) << p.check.str();
  EXPECT_GE(p.result.stats.schedule.give_ways, 4);
}

TEST(Coordinator, FleetsOfFiftyRobotsAndMoreAreScheduledAndChecked) {
  int candidates = 0;
  for (const std::uint64_t layout : {3u, 11u})
    for (const auto insertion : {scenario::Insertion::regret, scenario::Insertion::order}) {
      bench::FleetSize size{.robots = 52, .payloads = 8, .samples_per_island = 250, .layout_seed = layout};
      scenario::Scenario world = bench::fleet_world(size);
      world.planner.insertion = insertion;
      const Planned p = plan_scenario(io::scenario_yaml(world));
      EXPECT_EQ(p.result.status, planner::Status::solved) << "layout " << layout;
      EXPECT_TRUE(p.check.ok()) << "layout " << layout << ": " << p.check.str();
      for (const auto& t : p.result.tasks) EXPECT_EQ(t.status, planner::Status::solved) << t.message;
      EXPECT_EQ(p.json["schedule"]["robots"].size() <= 52, true);
      candidates += p.json["stats"]["improvement"]["iterations"].get<int>();
      EXPECT_GE(p.result.schedule.makespan, p.result.stats.makespan_bound.value);
    }
  EXPECT_GT(candidates, 0);  // the default improvement loop ran, and its plans were checked
}

// An archipelago of 36 robots and 8 payloads (the benchmark's layout 5).
// In task order, the first pass gives the last payload a robot that was
// busy with an earlier one another robot could have taken; the loop finds it.
TEST(Coordinator, TheImprovementLowersAFleetsMakespanTheSameWayEveryTime) {
  scenario::Scenario world = bench::fleet_world({.robots = 36, .payloads = 8, .layout_seed = 5});
  world.planner.insertion = scenario::Insertion::order;
  world.planner.improvement_iterations = 0;
  const Planned greedy = plan_scenario(io::scenario_yaml(world));
  world.planner.improvement_iterations = 8;
  const Planned improved = plan_scenario(io::scenario_yaml(world));
  const Planned again = plan_scenario(io::scenario_yaml(world));
  ASSERT_EQ(improved.result.status, planner::Status::solved);
  EXPECT_TRUE(improved.check.ok()) << improved.check.str();
  EXPECT_EQ(greedy.json["stats"]["improvement"]["iterations"], 0);
  EXPECT_GE(improved.json["stats"]["improvement"]["accepted"].get<int>(), 1);
  EXPECT_EQ(improved.json["stats"]["improvement"]["makespan_before"].get<double>(), greedy.result.schedule.makespan);
  EXPECT_LT(improved.result.schedule.makespan, 0.9 * greedy.result.schedule.makespan);
  EXPECT_GE(improved.result.schedule.makespan, improved.result.stats.makespan_bound.value);
  EXPECT_EQ(untimed(improved.json), untimed(again.json));
}

// The same archipelago: tried by regret, the payloads that would lose most
// without their best robots get them first, and the first pass alone ends
// well before the first pass in task order, and before its improvement.
TEST(Coordinator, RegretInsertionServesFirstThePayloadsThatWouldLoseMost) {
  scenario::Scenario world = bench::fleet_world({.robots = 36, .payloads = 8, .layout_seed = 5});
  world.planner.improvement_iterations = 0;
  world.planner.insertion = scenario::Insertion::order;
  const Planned in_order = plan_scenario(io::scenario_yaml(world));
  world.planner.insertion = scenario::Insertion::regret;
  const Planned by_regret = plan_scenario(io::scenario_yaml(world));
  const Planned again = plan_scenario(io::scenario_yaml(world));
  ASSERT_EQ(by_regret.result.status, planner::Status::solved);
  EXPECT_TRUE(by_regret.check.ok()) << by_regret.check.str();
  EXPECT_LT(by_regret.result.schedule.makespan, 0.8 * in_order.result.schedule.makespan);
  EXPECT_GE(by_regret.result.schedule.makespan, by_regret.result.stats.makespan_bound.value);
  EXPECT_EQ(untimed(by_regret.json), untimed(again.json));
}

// The harbour's two payloads both need the one truck on the west quay, one
// to start and one to end. Tried by regret, westbound goes first and the
// truck brings it home before it can fetch eastbound; the improvement puts
// eastbound first, and both cross at once.
TEST(Coordinator, TheImprovementPutsTheLastTaskBeforeTheOneThatKeptItsRobot) {
  scenario::Scenario world = io::load_scenario_text(example("harbour"), "harbour.yaml").scenario;
  world.planner.improvement_iterations = 0;
  const Planned first_pass = plan_scenario(io::scenario_yaml(world));
  world.planner.improvement_iterations = 8;
  const Planned improved = plan_scenario(io::scenario_yaml(world));
  ASSERT_EQ(improved.result.status, planner::Status::solved);
  EXPECT_TRUE(improved.check.ok()) << improved.check.str();
  EXPECT_LT(improved.result.schedule.makespan, 0.7 * first_pass.result.schedule.makespan);
  EXPECT_GE(improved.json["stats"]["improvement"]["accepted"].get<int>(), 1);
}

}  // namespace
}  // namespace itplan::test
