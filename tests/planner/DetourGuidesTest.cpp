// The scheduler's detour guides (distances to where legs end), dropped for a
// task that will not be scheduled again: the memory is freed and no later
// leg changes.
#include "support/Planning.hpp"

#include <gtest/gtest.h>

namespace itplan::test {
namespace {

TEST(DetourGuides, ForgettingATasksGuidesChangesNoLaterLeg) {
  const Planned p = plan_scenario(example("harbour"));
  ASSERT_EQ(p.result.status, planner::Status::solved);
  ASSERT_EQ(p.result.tasks.size(), 2u);
  planner::Planner planner(p.loaded.scenario, p.loaded.free_spaces, 7);
  planner.build();
  const planner::PlanResult result = planner.plan();
  const auto& s = planner.scenario();
  const auto [robot_types, names] = robots_of(s);
  const auto schedule = [&](bool forget, std::size_t* guides_before, std::size_t* guides_after) {
    graph::Roadmap copy = planner.roadmap();
    graph::EdgeValidator validator(planner.free_spaces(), s.planner.prm.resolution);
    schedule::Scheduler scheduler(copy, s.agent_types, robot_types, planner.robot_starts(), s.planner.prm.resolution,
                                  validator);
    EXPECT_FALSE(scheduler.add_task(0, result.tasks[0].subtasks, names, {}).has_value());
    *guides_before = scheduler.guides();
    if (forget) scheduler.forget_distances_of(result.tasks[0].subtasks);
    *guides_after = scheduler.guides();
    EXPECT_FALSE(scheduler.add_task(1, result.tasks[1].subtasks, names, {}).has_value());
    return scheduler.schedule();
  };
  std::size_t kept_before = 0, kept_after = 0, before = 0, after = 0;
  const schedule::Schedule kept = schedule(false, &kept_before, &kept_after);
  const schedule::Schedule forgotten = schedule(true, &before, &after);
  // The payload's pickup and dropoff guides go; the docks' (interaction vertices) stay.
  EXPECT_GT(before, 0u);
  EXPECT_LT(after, before);
  EXPECT_GT(after, 0u);
  EXPECT_EQ(kept_after, kept_before);
  ASSERT_EQ(kept.robots.size(), forgotten.robots.size());
  for (std::size_t r = 0; r < kept.robots.size(); ++r) {
    const auto& a = kept.robots[r].points();
    const auto& b = forgotten.robots[r].points();
    ASSERT_EQ(a.size(), b.size()) << "robot " << r;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].t, b[k].t);
      EXPECT_TRUE(a[k].pose == b[k].pose);
    }
  }
  EXPECT_EQ(kept.makespan, forgotten.makespan);
}

}  // namespace
}  // namespace itplan::test
