#include <itplan/Error.hpp>
#include <itplan/schedule/Trajectory.hpp>

#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <stdexcept>

namespace itplan::schedule {
void Trajectory::append(double t, const geometry::Pose2& pose) {
  if (points_.empty()) {
    points_.push_back({t, pose});
    return;
  }
  if (t < points_.back().t) throw UsageError("Trajectory::append: time runs backwards");
  const std::size_t n = points_.size();
  // A wait after a wait at the same pose only lengthens it.
  if (pose == points_[n - 1].pose && n >= 2 && pose == points_[n - 2].pose) {
    points_[n - 1].t = t;
    return;
  }
  if (pose == points_[n - 1].pose && t == points_[n - 1].t) return;
  points_.push_back({t, pose});
}

Trajectory Trajectory::of_points(std::vector<TimedPose> points) {
  for (std::size_t i = 1; i < points.size(); ++i)
    if (points[i].t < points[i - 1].t) throw UsageError("Trajectory::of_points: time runs backwards");
  Trajectory t;
  t.points_ = std::move(points);
  return t;
}

void Trajectory::drop_front(std::size_t n) {
  if (n >= points_.size()) throw UsageError("Trajectory::drop_front: would leave no point");
  points_.erase(points_.begin(), points_.begin() + static_cast<std::ptrdiff_t>(n));
}

Trajectory Trajectory::until(double t) const {
  std::vector<TimedPose> points;
  for (const auto& p : points_)
    if (p.t < t) points.push_back(p);
  points.push_back({t, at(t)});
  return of_points(std::move(points));
}

void Trajectory::extend(const Trajectory& next) {
  for (const auto& p : next.points()) append(p.t, p.pose);
}

geometry::Pose2 Trajectory::at(double t) const {
  if (t <= points_.front().t) return points_.front().pose;
  if (t >= points_.back().t) return points_.back().pose;
  const auto it =
      std::upper_bound(points_.begin(), points_.end(), t, [](double value, const TimedPose& p) { return value < p.t; });
  const TimedPose& b = *it;
  const TimedPose& a = *(it - 1);
  const double span = b.t - a.t;
  return span > 0.0 ? geometry::interpolate(a.pose, b.pose, (t - a.t) / span) : b.pose;
}

}  // namespace itplan::schedule
