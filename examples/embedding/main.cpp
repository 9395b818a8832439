// Plans with itplan from C++ alone, without any file: a canal splits a yard;
// a truck on each side and a boat on the canal; a dock on either bank. One
// crate crosses, then a second query moves another on the same roadmap.
#include <itplan/Error.hpp>
#include <itplan/planner/Planner.hpp>

#include <cstdio>
#include <numbers>

using namespace itplan;

scenario::Scenario canal() {
  scenario::Scenario s;
  s.name = "canal";
  s.world.bounds = {0, 0, 60, 30};
  s.world.default_terrain = "land";
  s.world.terrain.push_back({"water", {{27, 0}, {33, 0}, {33, 30}, {27, 30}}, {}});
  s.agent_types.push_back({"truck", {"land"}, geometry::BoxFootprint{2.0, 1.0}, 1.5, 1.0});
  s.agent_types.push_back({"boat", {"water"}, geometry::CircleFootprint{0.8}, 2.0, 1.0});
  s.robots.push_back({"west", "truck", {5, 15, 0}});
  s.robots.push_back({"east", "truck", {55, 15, std::numbers::pi}});
  s.robots.push_back({"ferry", "boat", {30, 25, std::numbers::pi / 2}});
  // A hand-off: the truck's interaction pose 1.6 m left of the template's
  // origin, the boat's 1.4 m right of it; they trade the crate in 3 s.
  s.templates.push_back(
      {"dock",
       3.0,
       {{"truck", {-6, 0, 0}, {-1.6, 0, 0}}, {"boat", {4, 0, std::numbers::pi}, {1.4, 0, std::numbers::pi}}}});
  s.placements.push_back({"dock", geometry::Pose2{27, 15, 0}, std::nullopt});
  s.placements.push_back({"dock", geometry::Pose2{33, 15, std::numbers::pi}, std::nullopt});
  s.tasks.push_back({"crate", {3, 15}, {57, 15}, 1.0});
  s.planner.prm.samples = 300;
  return s;
}

void print(const scenario::Scenario& s, const planner::PlanResult& r) {
  std::printf("status %s\n", planner::to_string(r.status));
  for (const auto& t : r.tasks) {
    std::printf("task %s: %s, cost %.2f s\n", r.queried[t.task].name.c_str(), planner::to_string(t.status), t.cost);
    for (const auto& sub : t.subtasks)
      std::printf("  %s (%s) carries it %.2f s%s\n", s.robots[sub.robot].name.c_str(),
                  s.agent_types[sub.type].name.c_str(), sub.duration, sub.handoff ? ", then hands over" : "");
  }
  std::printf("makespan %.2f s\n", r.schedule.makespan);
}

int main() {
  try {
    planner::Planner planner(canal(), /*seed=*/7);
    if (planner.build() != planner::Status::solved) return 1;
    const planner::PlanResult first = planner.plan();  // the scenario's own task
    print(planner.scenario(), first);
    // Another query on the same roadmap: a crate going the other way.
    const planner::PlanResult second = planner.plan({.tasks = {{"back", {56, 10}, {4, 20}, 1.0}}});
    print(planner.scenario(), second);
    planner.forget();
    return first.status == planner::Status::solved && second.status == planner::Status::solved ? 0 : 1;
  } catch (const itplan::Error& e) {  // every error itplan throws: bad input, misuse, ...
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
