#include <itplan/schedule/PlanFacts.hpp>

#include <algorithm>
#include <map>

namespace itplan::schedule {

double horizon(const Schedule& schedule) {
  double h = schedule.makespan;
  for (const Trajectory& t : schedule.robots)
    if (!t.empty()) h = std::max(h, t.end_time());
  for (const ScheduleEvent& e : schedule.events) h = std::max(h, e.time + e.duration);
  return h;
}

std::vector<Holding> holdings(const Schedule& schedule) {
  std::vector<Holding> out;
  std::map<int, Holding> held;  // by task, since its last pickup or hand-off
  for (const ScheduleEvent& e : schedule.events) {
    if (e.kind == EventKind::pickup) held[e.task] = {e.task, e.robot, e.time, e.time};
    if (e.kind == EventKind::handoff || e.kind == EventKind::dropoff) {
      const auto found = held.find(e.task);
      if (found != held.end()) {
        found->second.to = e.time;
        out.push_back(found->second);
      }
      if (e.kind == EventKind::handoff) held[e.task] = {e.task, e.to, e.time + e.duration, e.time + e.duration};
    }
  }
  return out;
}

geometry::Point2 payload_position(const Schedule& schedule, int task, double t, const geometry::Point2& start) {
  geometry::Point2 where = start;
  // A robot without a trajectory (a plan read from a file may name one) leaves the payload where it was.
  const auto at = [&](int robot, double time) {
    const bool known =
        robot >= 0 && robot < static_cast<int>(schedule.robots.size()) && !schedule.robots[robot].empty();
    return known ? schedule.robots[robot].at(time).position() : where;
  };
  for (const ScheduleEvent& e : schedule.events) {
    if (e.task != task) continue;
    if (e.time > t) break;
    if (e.kind == EventKind::pickup) where = at(e.robot, t);
    if (e.kind == EventKind::dropoff) where = at(e.robot, e.time);
    if (e.kind == EventKind::handoff)
      where = t < e.time + e.duration ? geometry::Point2(0.5 * (at(e.robot, t) + at(e.to, t))) : at(e.to, t);
  }
  return where;
}

}  // namespace itplan::schedule
