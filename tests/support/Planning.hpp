// Plans a scenario text in process and checks the result with the independent checker.
#pragma once

#include "support/Paths.hpp"
#include "support/PlanChecker.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/Planner.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace itplan::test {

struct Planned {
  io::LoadedScenario loaded;
  planner::PlanResult result;
  nlohmann::json json;
  std::string text;
  CheckReport check;

  // The agent types of the subtasks of task `t`, in order.
  std::vector<std::string> types(std::size_t t = 0) const {
    std::vector<std::string> out;
    for (const auto& s : result.tasks.at(t).subtasks) out.push_back(loaded.scenario.agent_types[s.type].name);
    return out;
  }
};

// A task's cost as planned (before any detour in the schedule).
// Each robot's agent type index and name, in the scenario's order, as the scheduler takes them.
struct RobotsOf {
  std::vector<int> types;
  std::vector<std::string> names;
};
inline RobotsOf robots_of(const scenario::Scenario& s) {
  RobotsOf out;
  for (const auto& r : s.robots) {
    out.types.push_back(s.agent_type_index(r.type));
    out.names.push_back(r.name);
  }
  return out;
}

inline double planned_cost(const planner::TaskPlan& t) { return t.planned_cost.value_or(t.cost); }

inline Planned plan_scenario(const std::string& yaml, std::uint64_t seed = 7,
                             planner::Method method = planner::Method::it) {
  Planned p;
  p.loaded = io::load_scenario_text(yaml, "test.yaml");
  planner::Planner planner(p.loaded.scenario, p.loaded.free_spaces, seed);
  planner.build();
  p.result = planner.plan({.method = method});
  p.text = io::plan_json(p.loaded.scenario, p.result, seed);
  p.json = nlohmann::json::parse(p.text);
  p.check = check_plan(p.loaded.scenario, p.loaded.free_spaces, p.json);
  return p;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string example(const std::string& name) {
  return read_text(std::filesystem::path(source_dir()) / "examples" / (name + ".yaml"));
}

// Replaces the first occurrence of `from` (which must occur).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the scenario";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace itplan::test
