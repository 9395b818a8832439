#include <itplan/planner/SessionPast.hpp>

#include <algorithm>

namespace itplan::planner {
namespace {

// Fewer points than this are not worth moving (each move re-indexes the
// reservations of every robot once).
constexpr std::size_t kPointsWorthMoving = 64;

}  // namespace

std::vector<std::size_t> SessionPast::cuts(double horizon, const schedule::Scheduler::Snapshot& reference) {
  std::vector<std::size_t> cut(reference.trajectories.size(), 0);
  std::size_t moving = 0, points = 0;
  for (std::size_t r = 0; r < cut.size(); ++r) {
    const auto& p = reference.trajectories[r].points();
    const auto at_or_before = static_cast<std::size_t>(
        std::upper_bound(p.begin(), p.end(), horizon, [](double t, const schedule::TimedPose& q) { return t < q.t; }) -
        p.begin());
    cut[r] = at_or_before > 2 ? at_or_before - 2 : 0;
    moving += cut[r];
    points += p.size();
  }
  if (moving < std::max(kPointsWorthMoving, points / 2)) cut.clear();
  return cut;
}

bool SessionPast::worth_moving(double horizon, const schedule::Scheduler::Snapshot& reference) const {
  return !cuts(horizon, reference).empty();
}

bool SessionPast::move_out(double horizon, const std::vector<char>& committed,
                           const std::vector<schedule::Scheduler::Snapshot*>& snapshots) {
  if (snapshots.empty()) return false;
  const auto& reference = snapshots.front()->trajectories;
  const std::vector<std::size_t> cut = cuts(horizon, *snapshots.front());
  if (cut.empty()) return false;
  std::size_t moving = 0;
  for (const std::size_t c : cut) moving += c;
  // The point each robot's rest starts at must be the same everywhere: the
  // session fixes the past, and a snapshot that disagreed would lose its own.
  for (const auto* s : snapshots) {
    if (s->trajectories.size() != reference.size()) return false;
    for (std::size_t r = 0; r < reference.size(); ++r) {
      const auto& p = s->trajectories[r].points();
      const auto& q = reference[r].points()[cut[r]];
      if (p.size() <= cut[r] || p[cut[r]].t != q.t || !(p[cut[r]].pose == q.pose)) return false;
    }
  }
  points_.resize(reference.size());
  for (std::size_t r = 0; r < reference.size(); ++r) {
    const auto& p = reference[r].points();
    points_[r].insert(points_[r].end(), p.begin(), p.begin() + static_cast<std::ptrdiff_t>(cut[r]));
  }
  points_moved_ += moving;
  const auto done = [&](int task) {
    return task >= 0 && static_cast<std::size_t>(task) < committed.size() && committed[task];
  };
  for (const auto& e : snapshots.front()->events)
    if (done(e.task)) events_.push_back(e);
  for (auto* s : snapshots) {
    for (std::size_t r = 0; r < reference.size(); ++r) s->trajectories[r].drop_front(cut[r]);
    std::erase_if(s->events, [&](const schedule::ScheduleEvent& e) { return done(e.task); });
    std::erase_if(s->carried, [&](const auto& c) { return done(c.first); });
  }
  return true;
}

schedule::Schedule SessionPast::events_from(schedule::Schedule live, double from) const {
  std::vector<schedule::ScheduleEvent> events;
  for (const auto& e : events_)
    if (e.time >= from) events.push_back(e);
  if (events.empty()) return live;
  events.insert(events.end(), live.events.begin(), live.events.end());
  std::stable_sort(events.begin(), events.end(),
                   [](const schedule::ScheduleEvent& a, const schedule::ScheduleEvent& b) { return a.time < b.time; });
  live.events = std::move(events);
  return live;
}

void SessionPast::retime(const std::function<double(const schedule::ScheduleEvent&)>& time_of) {
  for (auto& e : events_) e.time = time_of(e);
  std::erase_if(events_, [](const schedule::ScheduleEvent& e) { return e.time < 0.0; });
}

schedule::Schedule SessionPast::before(schedule::Schedule live) const {
  for (std::size_t r = 0; r < points_.size() && r < live.robots.size(); ++r) {
    if (points_[r].empty()) continue;
    std::vector<schedule::TimedPose> p;
    p.reserve(points_[r].size() + live.robots[r].points().size());
    p.insert(p.end(), points_[r].begin(), points_[r].end());
    p.insert(p.end(), live.robots[r].points().begin(), live.robots[r].points().end());
    live.robots[r] = schedule::Trajectory::of_points(std::move(p));
  }
  if (!events_.empty()) {
    // The archived events were scheduled before every live one: in time
    // order, ties in the order scheduled, as the whole schedule sorts them.
    std::vector<schedule::ScheduleEvent> events = events_;
    events.insert(events.end(), live.events.begin(), live.events.end());
    std::stable_sort(
        events.begin(), events.end(),
        [](const schedule::ScheduleEvent& a, const schedule::ScheduleEvent& b) { return a.time < b.time; });
    live.events = std::move(events);
    for (const auto& e : events_)
      if (e.kind == schedule::EventKind::dropoff) live.makespan = std::max(live.makespan, e.time);
  }
  return live;
}

}  // namespace itplan::planner
