#include "Timeline.hpp"

#include <algorithm>

namespace itplan::execution::detail {

const Stretch* Timeline::standing_around(double t) const {
  const auto it = std::upper_bound(standing.begin(), standing.end(), t,
                                   [](double value, const Stretch& s) { return value < s.t1; });
  return it != standing.end() && it->t0 < t && t < it->t1 ? &*it : nullptr;
}

std::vector<Timeline> timelines_of(const schedule::Schedule& schedule) {
  std::vector<Timeline> out(schedule.robots.size());
  for (std::size_t r = 0; r < out.size(); ++r) out[r].trajectory = schedule.robots[r];
  for (const auto& e : schedule.events)
    for (const int r : {e.robot, e.to}) {
      if (r < 0 || r >= static_cast<int>(out.size())) continue;
      auto& trajectory = out[r].trajectory;
      const double until = e.time + (e.kind == schedule::EventKind::handoff ? e.duration : 0.0);
      if (until > trajectory.end_time()) trajectory.append(until, trajectory.end_pose());
    }
  for (auto& line : out) {
    const auto& points = line.trajectory.points();
    for (std::size_t i = 1; i < points.size(); ++i) {
      if (!(points[i].pose == points[i - 1].pose) || !(points[i].t > points[i - 1].t)) continue;
      if (!line.standing.empty() && line.standing.back().t1 == points[i - 1].t)
        line.standing.back().t1 = points[i].t;
      else
        line.standing.push_back({points[i - 1].t, points[i].t});
    }
  }
  return out;
}

}  // namespace itplan::execution::detail
