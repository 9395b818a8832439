// The scenario file's sections read into the model (version, world, agent
// types with footprints and kinematics, templates, placements, robots,
// tasks, planner), each through the typed node reader.
#pragma once

#include "NodeReader.hpp"

#include <itplan/scenario/Scenario.hpp>

namespace itplan::io::detail {

class ScenarioReader final : public NodeReader {
 public:
  using NodeReader::NodeReader;
  // Pass 2: every section into the model, every problem collected.
  scenario::Scenario read(const YAML::Node& root);

 private:
  void read_version(const YAML::Node& root);
  void read_world(const YAML::Node& node, geometry::World& world);
  void read_agent_type(const std::string& name, const YAML::Node& node, const std::string& path, scenario::Scenario& s);
  void read_footprint(const YAML::Node& node, const std::string& path, geometry::Footprint& out);
  void read_kinematics(const YAML::Node& node, const std::string& path, geometry::AgentType& type);
  void read_template(const std::string& name, const YAML::Node& node, const std::string& path, scenario::Scenario& s);
  void read_placement(const YAML::Node& node, const std::string& path, scenario::Scenario& s);
  void read_planner(const YAML::Node& node, scenario::PlannerSettings& p);
};

}  // namespace itplan::io::detail
