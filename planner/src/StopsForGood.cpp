#include "StopsForGood.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/World.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace itplan::planner::detail {
namespace {

using core::kInf;

// The first time in [from, until) from which the trajectory comes within
// `reach` of `p`, as the start of the piece that does (where it was still
// clear, or `from`); infinity if it never does.
double first_reach(const schedule::Trajectory& trajectory, const geometry::Pose2& p, double reach, double from,
                   double until) {
  if (!(from < until)) return kInf;
  const auto& points = trajectory.points();
  // The points after `from` (a day's session holds hours before it).
  const auto first = std::upper_bound(points.begin(), points.end(), from,
                                      [](double t, const schedule::TimedPose& q) { return t < q.t; });
  const auto last =
      std::lower_bound(first, points.end(), until, [](const schedule::TimedPose& q, double t) { return q.t < t; });
  // Standing from `from` on (idle, or at its end): it goes nowhere near anyone.
  const geometry::Pose2 at_from = trajectory.at(from);
  const geometry::Pose2 at_until = trajectory.at(std::min(until, trajectory.end_time()));
  if (at_until == at_from && std::all_of(first, last, [&](const schedule::TimedPose& q) { return q.pose == at_from; }))
    return kInf;
  if (std::hypot(at_from.x - p.x, at_from.y - p.y) <= reach) return from;
  double t0 = from;
  geometry::Pose2 a = at_from;
  for (auto it = first;; ++it) {
    const bool end = it == last;
    const double t1 = end ? std::min(until, trajectory.end_time()) : it->t;
    const geometry::Pose2 b = end ? at_until : it->pose;
    if (t1 > t0 && geometry::point_segment_distance(p.position(), a.position(), b.position()) <= reach) return t0;
    if (end) return kInf;
    t0 = t1;
    a = b;
  }
}

}  // namespace

bool happens(const schedule::ScheduleEvent& e, const std::vector<double>& stops) {
  double stop = stops[e.robot];
  if (e.to >= 0) stop = std::min(stop, stops[e.to]);
  return e.duration > 0.0 ? e.time + e.duration <= stop : e.time < stop;
}

std::vector<double> stops_for_good(const schedule::Schedule& schedule, const std::vector<schedule::Mover>& movers,
                                   double time_step, std::vector<double> stops) {
  const std::size_t n = stops.size();
  // Each pass only moves stops earlier, to a time from a finite set: it ends.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t b = 0; b < n; ++b) {
      if (!std::isfinite(stops[b])) continue;
      const geometry::Pose2 p = schedule.robots[b].at(stops[b]);
      for (std::size_t a = 0; a < n; ++a) {
        if (a == b) continue;
        const double reach =
            movers[a].radius + movers[b].radius + 0.5 * time_step * (movers[a].point_speed + movers[b].point_speed);
        const double t = first_reach(schedule.robots[a], p, reach, stops[b], stops[a]);
        if (t < stops[a]) stops[a] = t, changed = true;
      }
    }
    // A hand-off that does not happen holds the robot that came for it at the dock.
    for (const auto& e : schedule.events) {
      if (e.kind != schedule::EventKind::handoff || happens(e, stops)) continue;
      for (const int r : {e.robot, e.to})
        if (e.time < stops[r]) stops[r] = e.time, changed = true;
    }
  }
  return stops;
}

}  // namespace itplan::planner::detail
