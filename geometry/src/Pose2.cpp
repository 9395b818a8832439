#include <itplan/geometry/Pose2.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

namespace itplan::geometry {

double wrap_angle(double angle) {
  double a = std::remainder(angle, 2.0 * std::numbers::pi);  // in [-pi, pi]
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

double angle_difference(double from, double to) {
  return std::remainder(to - from, 2.0 * std::numbers::pi);
}

Eigen::Isometry2d Pose2::isometry() const {
  Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
  t.linear() = rotation().toRotationMatrix();
  t.translation() = position();
  return t;
}

Point2 Pose2::transform(const Point2& local) const {
  return position() + rotation() * local;
}

Pose2 compose(const Pose2& a, const Pose2& b) {
  const Point2 p = a.transform(b.position());
  return {p.x(), p.y(), wrap_angle(a.theta + b.theta)};
}

Pose2 inverse(const Pose2& p) {
  const Point2 t = -(p.rotation().inverse() * p.position());
  return {t.x(), t.y(), wrap_angle(-p.theta)};
}

std::string to_string(const Pose2& p) {
  std::ostringstream s;
  s << "[" << p.x << ", " << p.y << ", " << p.theta << "]";
  return s.str();
}

}  // namespace itplan::geometry
