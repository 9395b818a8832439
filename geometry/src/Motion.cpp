#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <cmath>

namespace itplan::geometry {

Pose2 interpolate(const Pose2& from, const Pose2& to, double s) {
  return {from.x + s * (to.x - from.x), from.y + s * (to.y - from.y),
          wrap_angle(from.theta + s * angle_difference(from.theta, to.theta))};
}

double motion_duration(const AgentType& type, const Pose2& from, const Pose2& to) {
  const double distance = std::hypot(to.x - from.x, to.y - from.y);
  const double turn = std::abs(angle_difference(from.theta, to.theta));
  return std::max(distance / type.speed, turn / type.angular_speed);
}

long motion_steps(const Pose2& from, const Pose2& to, double bounding_radius, double resolution) {
  const double distance = std::hypot(to.x - from.x, to.y - from.y);
  const double sweep = std::abs(angle_difference(from.theta, to.theta)) * bounding_radius;
  const double steps = std::ceil(std::max(distance, sweep) / resolution);
  return std::max(1L, static_cast<long>(steps));
}

}  // namespace itplan::geometry
