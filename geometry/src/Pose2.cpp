#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/Pose2.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

namespace itplan::geometry {

// Within three half-turns, one subtraction of 2 pi gives exactly what
// std::remainder gives (Sterbenz), at a fraction of its cost on hot paths.
double wrap_angle(double angle) {
  constexpr double pi = std::numbers::pi, turn = 2.0 * std::numbers::pi;
  if (angle > -pi && angle <= pi) return angle;
  if (angle > pi && angle < 3.0 * pi) return angle - turn;
  if (angle <= -pi && angle > -3.0 * pi) return angle + turn;
  double a = std::remainder(angle, turn);  // in [-pi, pi]
  if (a <= -pi) a += turn;
  return a;
}

double angle_difference(double from, double to) {
  constexpr double pi = std::numbers::pi, turn = 2.0 * std::numbers::pi;
  const double d = to - from;
  if (d >= -pi && d <= pi) return d;
  if (d > pi && d < 3.0 * pi) return d - turn;
  if (d < -pi && d > -3.0 * pi) return d + turn;
  return std::remainder(d, turn);
}

Eigen::Isometry2d Pose2::isometry() const {
  Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
  t.linear() = rotation().toRotationMatrix();
  t.translation() = position();
  return t;
}

Point2 Pose2::transform(const Point2& local) const { return position() + rotation() * local; }

Pose2 compose(const Pose2& a, const Pose2& b) {
  const Point2 p = a.transform(b.position());
  return {p.x(), p.y(), wrap_angle(a.theta + b.theta)};
}

Pose2 inverse(const Pose2& p) {
  const Point2 t = -(p.rotation().inverse() * p.position());
  return {t.x(), t.y(), wrap_angle(-p.theta)};
}

std::string to_string(const Pose2& p) {
  std::ostringstream s = core::text_stream();
  s << "[" << p.x << ", " << p.y << ", " << p.theta << "]";
  return s.str();
}

}  // namespace itplan::geometry
