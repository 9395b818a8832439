#include <itplan/schedule/PlanFacts.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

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

namespace {

// The last k with k * step on the grid, and whether the horizon follows it.
std::pair<std::size_t, bool> grid(double horizon, double step) {
  if (!(horizon > 0)) return {0, false};
  const double steps = std::floor(horizon / step + 1e-9);
  return {static_cast<std::size_t>(steps), horizon - steps * step > 1e-9 * step};
}

}  // namespace

std::size_t sample_count(double horizon, double step) {
  const auto [last, then_horizon] = grid(horizon, step);
  return last + 1 + (then_horizon ? 1 : 0);
}

std::vector<double> sample_times(double horizon, double step) {
  const auto [last, then_horizon] = grid(horizon, step);
  std::vector<double> times;
  times.reserve(last + 2);
  for (std::size_t k = 0; k <= last; ++k) times.push_back(static_cast<double>(k) * step);
  if (then_horizon) times.push_back(horizon);
  return times;
}

double event_time(const Schedule& schedule, int task, EventKind kind) {
  for (const auto& e : schedule.events)
    if (e.task == task && e.kind == kind) return e.time;
  return -1.0;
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
