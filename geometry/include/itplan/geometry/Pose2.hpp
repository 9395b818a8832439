// SE(2) poses [x, y, theta] with composition and inverse.
// The world pose of a template pose p under a placement pose P is compose(P, p)
// (docs/formats.md section 1: "P ∘ p").
// Paper: Section III (configurations of planar robots, SE(2)).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace itplan::geometry {

using Point2 = Eigen::Vector2d;

// Wraps an angle into (-pi, pi].
double wrap_angle(double angle);

// The signed short-way turn from `from` to `to`, in [-pi, pi].
double angle_difference(double from, double to);

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Point2 position() const { return {x, y}; }
  Eigen::Rotation2Dd rotation() const { return Eigen::Rotation2Dd(theta); }
  Eigen::Isometry2d isometry() const;

  // A point given in this pose's frame, in the parent frame.
  Point2 transform(const Point2& local) const;

  friend bool operator==(const Pose2&, const Pose2&) = default;
};

// a ∘ b: b expressed in a's frame, mapped into a's parent frame. Theta is wrapped.
Pose2 compose(const Pose2& a, const Pose2& b);

// The pose q with compose(p, q) == identity (up to rounding).
Pose2 inverse(const Pose2& p);

// "[x, y, theta]" with 6 significant digits, for messages.
std::string to_string(const Pose2& p);

}  // namespace itplan::geometry
