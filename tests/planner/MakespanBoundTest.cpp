// The makespan's lower bound: exact where it can be worked out by hand, and
// a bound: no schedule found by trying every order and every assignment of
// robots on tiny worlds ends before it.
#include "support/Planning.hpp"
#include "support/RandomWorlds.hpp"

#include <itplan/graph/Components.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace itplan::test {
namespace {

double bound_of(const Planned& p) { return p.json["stats"]["makespan_lower_bound"].get<double>(); }

TEST(MakespanBound, TheRiverIsDriveCarryAndTwoHandoffsAtFullSpeed) {
  const Planned p = plan_scenario(example("river"));
  ASSERT_EQ(p.result.status, planner::Status::solved);
  // truck1 drives 5 m less the radius to the payload, carries it 43.2 - 5 m
  // less the radius to the dock, hands over (4 s; boat1 is there sooner),
  // the boat crosses 6 m at 2 m/s, hands over (truck2 is there sooner), and
  // truck2 carries 95 - 56.8 m less the radius: all at 1.5 m/s.
  const double expected = 4.0 / 1.5 + 37.2 / 1.5 + 4.0 + 6.0 / 2.0 + 4.0 + 37.2 / 1.5;
  EXPECT_NEAR(bound_of(p), expected, 1e-6);
  EXPECT_NEAR(p.json["stats"]["makespan_bound"]["delivery"].get<double>(), expected, 1e-6);
  // Both trucks' least carrying and handing, shared between them.
  EXPECT_NEAR(p.json["stats"]["makespan_bound"]["workload"].get<double>(), (37.2 / 1.5 * 2 + 8.0) / 2, 1e-6);
  EXPECT_GE(p.result.schedule.makespan, expected);
}

// One round cart, a square obstacle between the payload and its goal: the
// bound goes round the obstacle's corners, not through it.
TEST(MakespanBound, GoesRoundObstaclesNotThroughThem) {
  const std::string yaml =
      "version: 1\nname: block\nworld:\n  bounds: [0, 0, 60, 40]\n  default_terrain: land\n  obstacles:\n"
      "    - polygon: [[25, 15], [35, 15], [35, 25], [25, 25]]\n"
      "agent_types:\n  cart: {terrain: [land], footprint: {circle: 0.5}, speed: 1.0}\n"
      "robots:\n  - {name: c, type: cart, start: [5, 20, 0]}\n"
      "tasks:\n  - {name: p, start: [10, 20], goal: [50, 20], radius: 1.0}\nplanner: {samples: 400}\n";
  const Planned p = plan_scenario(yaml);
  ASSERT_EQ(p.result.status, planner::Status::solved);
  const double around = 2 * std::hypot(15.0, 5.0) + 10.0;
  EXPECT_NEAR(bound_of(p), (5.0 - 1.0) + (around - 2.0), 1e-6);
  EXPECT_GE(p.result.schedule.makespan, bound_of(p));
}

// A hand-off starts no earlier than the nearest receiver could be there:
// with a slow boat, its drive to the dock is what the bound waits for.
TEST(MakespanBound, AHandoffWaitsForTheNearestReceiver) {
  const std::string river = example("river");
  const Planned fast = plan_scenario(river);
  const Planned slow = plan_scenario(replaced(river, "speed: 2.0", "speed: 0.25"));
  ASSERT_EQ(slow.result.status, planner::Status::solved);
  // boat1 drives from (50, 50) to the first dock's boat pose (47, 30) at
  // 0.25 m/s, long after truck1 is there; then both hand-offs, the 6 m
  // crossing and truck2's carry.
  EXPECT_NEAR(bound_of(slow), std::hypot(3.0, 20.0) / 0.25 + 4.0 + 6.0 / 0.25 + 4.0 + 37.2 / 1.5, 1e-6);
  EXPECT_GT(bound_of(slow), bound_of(fast));
  EXPECT_GE(slow.result.schedule.makespan, bound_of(slow));
}

// Every schedule of the planner's task flows: every order of the tasks,
// every robot of the right type (in the right roadmap component) for
// every subtask. The least makespan of those that can be scheduled; NaN
// when there are more than `most` assignments to try in one order.
double least_makespan_over_assignments(const Planned& p, std::uint64_t seed, int* schedules, double most = 400) {
  planner::Planner planner(p.loaded.scenario, p.loaded.free_spaces, seed);
  planner.build();
  const planner::PlanResult result = planner.plan();
  graph::Roadmap roadmap = planner.roadmap();  // with this query's task nodes
  const auto& s = planner.scenario();
  const auto [robot_types, names] = robots_of(s);
  const std::vector<graph::VertexId> component = graph::motion_components(roadmap);
  std::vector<int> order(result.tasks.size());
  std::iota(order.begin(), order.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  *schedules = 0;
  do {
    // Subtasks of all tasks in this order, each assignment counted as a mixed-radix number.
    std::vector<std::vector<search::Subtask>> flows;
    for (const int t : order) flows.push_back(result.tasks[t].subtasks);
    std::vector<std::vector<int>> options;
    for (auto& flow : flows)
      for (auto& sub : flow) {
        std::vector<int> can;
        for (std::size_t r = 0; r < robot_types.size(); ++r)
          if (robot_types[r] == sub.type && component[planner.robot_starts()[r]] == component[sub.vertices.front()])
            can.push_back(static_cast<int>(r));
        options.push_back(can);
      }
    double combinations = 1;
    for (const auto& o : options) combinations *= static_cast<double>(o.size());
    if (combinations > most) return std::nan("");
    std::vector<std::size_t> pick(options.size(), 0);
    for (;;) {
      std::size_t k = 0;
      bool valid = true;
      for (auto& flow : flows)
        for (std::size_t i = 0; i < flow.size(); ++i, ++k) {
          flow[i].robot = options[k].at(pick[k]);
          if (i > 0 && flow[i].robot == flow[i - 1].robot) valid = false;  // no hand-off to oneself
        }
      if (valid) {
        graph::Roadmap copy = roadmap;
        graph::EdgeValidator validator(planner.free_spaces(), s.planner.prm.resolution);
        schedule::Scheduler scheduler(copy, s.agent_types, robot_types, planner.robot_starts(),
                                      s.planner.prm.resolution, validator);
        bool all = true;
        for (std::size_t f = 0; f < flows.size() && all; ++f)
          all = !scheduler.add_task(order[f], flows[f], names, {}).has_value();
        if (all) {
          ++*schedules;
          best = std::min(best, scheduler.schedule().makespan);
        }
      }
      std::size_t d = 0;
      while (d < pick.size() && ++pick[d] == options[d].size()) pick[d++] = 0;
      if (d == pick.size()) break;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(MakespanBound, NoOrderOrAssignmentOfTheHarbourEndsBeforeIt) {
  const Planned p = plan_scenario(example("harbour"));
  ASSERT_EQ(p.result.status, planner::Status::solved);
  int schedules = 0;
  const double least = least_makespan_over_assignments(p, 7, &schedules);
  EXPECT_GT(schedules, 10);  // 2 orders, 3 trucks on two banks, 2 boats
  EXPECT_GE(least + 1e-9, bound_of(p));
  EXPECT_LE(least, p.result.schedule.makespan + 1e-9);
  // Not a trivial bound: within 1.5 of the best schedule found.
  EXPECT_GT(bound_of(p), least / 1.5);
}

RC_GTEST_PROP(MakespanBoundProperties, NoOrderOrAssignmentInARandomYardEndsBeforeIt, ()) {
  const std::string text = random_yard();
  RC_LOG() << text;
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000);
  const Planned p = plan_scenario(text, seed);
  RC_PRE(p.result.status == planner::Status::solved);
  int schedules = 0;
  const double least = least_makespan_over_assignments(p, seed, &schedules, 16);
  RC_PRE(!std::isnan(least));
  RC_ASSERT(schedules > 0);
  RC_ASSERT(least + 1e-9 >= bound_of(p));
  RC_ASSERT(p.result.schedule.makespan + 1e-9 >= bound_of(p));
}

RC_GTEST_PROP(MakespanBoundProperties, NoPlanOnARandomRiverEndsBeforeIt, ()) {
  const std::string text = random_river();
  RC_LOG() << text;
  const Planned p = plan_scenario(text, *rc::gen::inRange<std::uint64_t>(1, 1000));
  RC_PRE(p.result.status == planner::Status::solved);
  RC_ASSERT(bound_of(p) > 0.0);
  RC_ASSERT(p.result.schedule.makespan + 1e-9 >= bound_of(p));
}

}  // namespace
}  // namespace itplan::test
