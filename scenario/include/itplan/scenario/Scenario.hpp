// A whole planning problem as plain values: what a scenario file holds, and what
// a program builds in C++ without any file.
// Paper: Section III (the problem: environment, agent types, robots, tasks) plus templates (IV-A).
#pragma once

#include <itplan/geometry/AgentType.hpp>
#include <itplan/geometry/World.hpp>
#include <itplan/graph/PrmSettings.hpp>
#include <itplan/graph/SearchAlgorithm.hpp>
#include <itplan/scenario/Task.hpp>
#include <itplan/templates/Placement.hpp>
#include <itplan/templates/TemplateSpec.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace itplan::scenario {

// Which task the coordinator tries next (planner/src/Insertion.cpp).
enum class Insertion {
  regret,  // the one that loses most without its best robots
  order,   // the next in the scenario's (or query's) order
};

struct PlannerSettings {
  graph::PrmSettings prm;
  templates::TemplateSettings templates;
  graph::SearchAlgorithm search = graph::SearchAlgorithm::astar;
  bool smoothing = true;  // shorten and smooth the subtasks' paths (search/PathSmoothing.hpp)
  // Carriers may leave their planned paths to go round or pass others (schedule/Sipp.hpp).
  bool detours = true;
  // Candidate schedules the improvement loop may make (planner/src/Improvement.cpp); 0: none.
  long improvement_iterations = 8;
  Insertion insertion = Insertion::regret;
};

struct Scenario {
  std::string name;
  std::optional<std::uint64_t> seed;  // default seed; the command line overrides it
  geometry::World world;
  std::vector<geometry::AgentType> agent_types;
  std::vector<Robot> robots;
  std::vector<templates::TemplateSpec> templates;
  std::vector<templates::Placement> placements;
  std::vector<Task> tasks;
  PlannerSettings planner;

  const geometry::AgentType* find_agent_type(const std::string& name) const;
  const templates::TemplateSpec* find_template(const std::string& name) const;
  // Indices into agent_types and templates; -1 for an unknown name.
  int agent_type_index(const std::string& name) const;
  int template_index(const std::string& name) const;
  // Index into robots; -1 for an unknown name.
  int robot_index(const std::string& name) const;
};

}  // namespace itplan::scenario
