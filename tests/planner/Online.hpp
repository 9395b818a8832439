// An online session over a small scenario, and the helpers its tests share.
#pragma once

#include "support/Planning.hpp"

#include <itplan/planner/Session.hpp>

#include <memory>
#include <string>

namespace itplan::test {

// An open yard of carts: one type, no hand-offs, so who serves what is the
// session's choice alone.
inline std::string yard(const std::string& robots) {
  return "version: 1\nname: yard\nseed: 3\n"
         "world:\n  bounds: [0, 0, 100, 60]\n  default_terrain: land\n"
         "  obstacles:\n    - polygon: [[30, 10], [34, 10], [34, 20], [30, 20]]\n"
         "agent_types:\n  cart:\n    terrain: [land]\n    footprint: {box: [2.0, 1.0]}\n    speed: 1.5\n"
         "    angular_speed: 1.0\n"
         "robots:\n" +
         robots +
         "tasks: []\n"
         "planner: {samples: 300, k: 10, resolution: 0.1}\n";
}

inline const std::string kTwoCarts =
    "  - {name: west, type: cart, start: [10, 30, 0]}\n"
    "  - {name: east, type: cart, start: [90, 30, 3.14159]}\n";

inline scenario::Task task(const std::string& name, double sx, double sy, double gx, double gy, double release) {
  return {name, {sx, sy}, {gx, gy}, 1.0, release};
}

struct Online {
  io::LoadedScenario loaded;
  std::unique_ptr<planner::Planner> planner;
  std::unique_ptr<planner::Session> session;

  explicit Online(const std::string& text, std::uint64_t seed = 7) {
    loaded = io::load_scenario_text(text, "online.yaml");
    planner = std::make_unique<planner::Planner>(loaded.scenario, loaded.free_spaces, seed);
    planner->build();
    session = std::make_unique<planner::Session>(*planner);
  }
  // The plan as plan.json, and what the independent checker says of it
  // (the session's tasks are the scenario's, for the checker).
  nlohmann::json json(const planner::PlanResult& result) const {
    scenario::Scenario s = loaded.scenario;
    s.tasks = result.queried;
    return nlohmann::json::parse(io::plan_json(s, result, 7));
  }
  CheckReport check(const planner::PlanResult& result) const {
    scenario::Scenario s = loaded.scenario;
    s.tasks = result.queried;
    return check_plan(s, loaded.free_spaces, json(result));
  }
};

inline double event_time(const planner::PlanResult& r, int task, schedule::EventKind kind) {
  for (const auto& e : r.schedule.events)
    if (e.task == task && e.kind == kind) return e.time;
  return -1.0;
}

inline int robot_of(const planner::PlanResult& r, int task) { return r.tasks.at(task).subtasks.front().robot; }

}  // namespace itplan::test
