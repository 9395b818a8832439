// An agent type: where its robots may stand, their shape and their speeds.
// Paper: Section III (agent types: robots of one kind share a C-space).
#pragma once

#include <itplan/geometry/Footprint.hpp>

#include <string>
#include <vector>

namespace itplan::geometry {

struct AgentType {
  std::string name;
  std::vector<std::string> terrain;  // kinds its whole footprint must lie on
  Footprint footprint = BoxFootprint{};
  double speed = 1.0;          // m/s
  double angular_speed = 1.0;  // rad/s

  bool allows(const std::string& kind) const;
};

}  // namespace itplan::geometry
