#include <itplan/scenario/Scenario.hpp>

#include <algorithm>

namespace itplan::scenario {

const geometry::AgentType* Scenario::find_agent_type(const std::string& type_name) const {
  const auto it =
      std::find_if(agent_types.begin(), agent_types.end(), [&](const auto& t) { return t.name == type_name; });
  return it == agent_types.end() ? nullptr : &*it;
}

const templates::TemplateSpec* Scenario::find_template(const std::string& template_name) const {
  const auto it =
      std::find_if(templates.begin(), templates.end(), [&](const auto& t) { return t.name == template_name; });
  return it == templates.end() ? nullptr : &*it;
}

int Scenario::agent_type_index(const std::string& type_name) const {
  const auto* type = find_agent_type(type_name);
  return type ? static_cast<int>(type - agent_types.data()) : -1;
}

int Scenario::robot_index(const std::string& robot_name) const {
  for (std::size_t r = 0; r < robots.size(); ++r)
    if (robots[r].name == robot_name) return static_cast<int>(r);
  return -1;
}

int Scenario::template_index(const std::string& template_name) const {
  const auto* spec = find_template(template_name);
  return spec ? static_cast<int>(spec - templates.data()) : -1;
}

}  // namespace itplan::scenario
