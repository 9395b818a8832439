// An agent type: where its robots may stand, their shape and their speeds.
// Paper: Section III (agent types: robots of one kind share a C-space).
#pragma once

#include <itplan/geometry/Footprint.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace itplan::geometry {

// How a type's robots move between two poses (docs/formats.md, "Kinematics").
enum class MotionModel : std::uint8_t {
  holonomic,   // straight in (x, y), the heading turning the short way, at once
  dubins,      // a car driving forward only, turning no tighter than the radius
  reeds_shepp  // a car driving forward and in reverse, turning no tighter than the radius
};
const char* to_string(MotionModel model);

struct Kinematics {
  MotionModel model = MotionModel::holonomic;
  double turning_radius = 0.0;  // metres; used by dubins and reeds_shepp
  friend bool operator==(const Kinematics&, const Kinematics&) = default;
};

struct AgentType {
  std::string name;
  std::vector<std::string> terrain;  // kinds its whole footprint must lie on
  Footprint footprint = BoxFootprint{};
  double speed = 1.0;          // m/s
  double angular_speed = 1.0;  // rad/s
  Kinematics kinematics{};

  bool allows(const std::string& kind) const;
  bool holonomic() const { return kinematics.model == MotionModel::holonomic; }
  // Whether the motion from b to a is the motion from a to b driven backwards
  // (holonomic and Reeds-Shepp; not Dubins, which cannot reverse).
  bool reversible() const { return kinematics.model != MotionModel::dubins; }
};

}  // namespace itplan::geometry
