#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <cmath>

namespace itplan::geometry {

Pose2 interpolate(const Pose2& from, const Pose2& to, double s) {
  return {from.x + s * (to.x - from.x), from.y + s * (to.y - from.y),
          wrap_angle(from.theta + s * angle_difference(from.theta, to.theta))};
}

Curve motion_curve(const AgentType& type, const Pose2& from, const Pose2& to) {
  const double r = type.kinematics.turning_radius;
  return type.kinematics.model == MotionModel::dubins ? dubins_curve(from, to, r) : reeds_shepp_curve(from, to, r);
}

namespace {

// Seconds per metre along a piece: an arc may be slowed by the turn rate.
double pace(const AgentType& type, const CurvePiece& piece, double radius) {
  const double forward = 1.0 / type.speed;
  return piece.steer == Steer::straight ? forward : std::max(forward, 1.0 / (radius * type.angular_speed));
}

}  // namespace

double curve_duration(const AgentType& type, const Curve& curve) {
  double t = 0.0;
  for (int i = 0; i < curve.size(); ++i)
    t += std::abs(curve.piece(i).length) * pace(type, curve.piece(i), curve.radius());
  return t;
}

double motion_duration(const AgentType& type, const Pose2& from, const Pose2& to) {
  if (!type.holonomic()) return curve_duration(type, motion_curve(type, from, to));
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

std::vector<MotionSample> motion_samples(const AgentType& type, const Pose2& from, const Pose2& to, double resolution) {
  if (type.holonomic()) return {{0.0, from}, {motion_duration(type, from, to), to}};
  const Curve curve = motion_curve(type, from, to);
  std::vector<MotionSample> out{{0.0, from}};
  Pose2 start = from;
  double t = 0.0;
  for (int i = 0; i < curve.size(); ++i) {
    const CurvePiece& piece = curve.piece(i);
    const double length = std::abs(piece.length);
    const long steps = std::max(1L, static_cast<long>(std::ceil(length / resolution)));
    const double seconds = length * pace(type, piece, curve.radius());
    for (long k = 1; k <= steps; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(steps);
      out.push_back({t + f * seconds, drive(start, piece.steer, f * piece.length, curve.radius())});
    }
    start = out.back().pose;
    t += seconds;
  }
  // The end exactly, not as rounding leaves it.
  out.back().pose = to;
  if (out.size() == 1) out.push_back({0.0, to});
  return out;
}

}  // namespace itplan::geometry
