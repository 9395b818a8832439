#include <itplan/search/Scenario.hpp>

#include <algorithm>

namespace itplan::search {

const geometry::AgentType* Scenario::find_agent_type(const std::string& type_name) const {
  const auto it = std::find_if(agent_types.begin(), agent_types.end(),
                               [&](const auto& t) { return t.name == type_name; });
  return it == agent_types.end() ? nullptr : &*it;
}

const templates::TemplateSpec* Scenario::find_template(const std::string& template_name) const {
  const auto it = std::find_if(templates.begin(), templates.end(),
                               [&](const auto& t) { return t.name == template_name; });
  return it == templates.end() ? nullptr : &*it;
}

}  // namespace itplan::search
