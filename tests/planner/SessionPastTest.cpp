// The session's past kept apart from its scheduler: what is moved out and
// put back gives the schedule as it was, point for point and event for
// event; snapshots that do not share it keep it.
#include <itplan/planner/SessionPast.hpp>

#include <gtest/gtest.h>

namespace itplan::test {
namespace {

using schedule::EventKind;
using schedule::Scheduler;
using schedule::Trajectory;

// A robot that moves one metre every 10 s for `moves` moves, waits there
// until `until`, and then (when `then` is set) moves once more.
Trajectory shuttle(int moves, double until, bool then) {
  Trajectory t(0.0, {0.0, 0.0, 0.0});
  for (int i = 1; i <= moves; ++i) t.append(10.0 * i, {static_cast<double>(i), 0.0, 0.0});
  t.append(until, t.end_pose());
  if (then) t.append(until + 10.0, {0.0, 5.0, 0.0});
  return t;
}

Scheduler::Snapshot snapshot(bool later_task) {
  Scheduler::Snapshot s;
  s.trajectories = {shuttle(40, 500.0, later_task), shuttle(30, 450.0, false)};
  s.parked = {0, 1};
  s.events = {{100.0, 0, EventKind::pickup, 0},
              {300.0, 0, EventKind::dropoff, 0},
              {200.0, 1, EventKind::pickup, 1},
              {380.0, 1, EventKind::dropoff, 1}};
  if (later_task)
    s.events.push_back({505.0, 2, EventKind::pickup, 0}), s.events.push_back({510.0, 2, EventKind::dropoff, 0});
  s.carried = {{0, {{1, 2}}}, {1, {{3}}}};
  if (later_task) s.carried.push_back({2, {{4}}});
  return s;
}

bool same(const schedule::Schedule& a, const schedule::Schedule& b) {
  if (a.robots.size() != b.robots.size() || a.events.size() != b.events.size() || a.makespan != b.makespan)
    return false;
  for (std::size_t r = 0; r < a.robots.size(); ++r) {
    const auto &p = a.robots[r].points(), &q = b.robots[r].points();
    if (p.size() != q.size()) return false;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p[i].t != q[i].t || !(p[i].pose == q[i].pose)) return false;
  }
  for (std::size_t i = 0; i < a.events.size(); ++i)
    if (a.events[i].time != b.events[i].time || a.events[i].task != b.events[i].task ||
        a.events[i].kind != b.events[i].kind)
      return false;
  return true;
}

TEST(SessionPast, WhatIsMovedOutAndPutBackIsTheScheduleAsItWas) {
  Scheduler::Snapshot committed = snapshot(false), planned = snapshot(true);
  const schedule::Schedule whole_committed = Scheduler::schedule_of(committed),
                           whole_planned = Scheduler::schedule_of(planned);
  planner::SessionPast past;
  const std::vector<char> done = {1, 1, 0};
  ASSERT_TRUE(past.move_out(460.0, done, {&committed, &planned}));
  // Each robot keeps its last two points at or before the horizon.
  EXPECT_EQ(past.points(), 39u + 30u);
  EXPECT_EQ(planned.trajectories[0].points().size(), 4u);
  EXPECT_EQ(planned.trajectories[0].points().front().t, 390.0);
  EXPECT_EQ(committed.trajectories[1].points().size(), 2u);
  // The committed tasks' events and carried paths are out; the later task's stay.
  ASSERT_EQ(planned.events.size(), 2u);
  EXPECT_EQ(planned.events[0].task, 2);
  ASSERT_EQ(planned.carried.size(), 1u);
  EXPECT_EQ(planned.carried[0].first, 2);
  EXPECT_TRUE(committed.events.empty());

  EXPECT_TRUE(same(past.before(Scheduler::schedule_of(committed)), whole_committed));
  EXPECT_TRUE(same(past.before(Scheduler::schedule_of(planned)), whole_planned));
  // What is appended to the rest merges with its waits as it would have.
  Trajectory rest = committed.trajectories[1], whole = whole_committed.robots[1];
  rest.append(600.0, rest.end_pose());
  whole.append(600.0, whole.end_pose());
  schedule::Schedule appended = Scheduler::schedule_of(committed);
  appended.robots[1] = rest;
  EXPECT_EQ(past.before(appended).robots[1].points().size(), whole.points().size());
}

TEST(SessionPast, NothingMovesWhenLittleWouldOrASnapshotHasAnotherPast) {
  planner::SessionPast past;
  Scheduler::Snapshot a = snapshot(false), b = snapshot(true);
  EXPECT_FALSE(past.move_out(25.0, {1, 1, 0}, {&a, &b}));  // 2 points of 74
  EXPECT_EQ(a.trajectories[0].points().size(), 42u);
  Scheduler::Snapshot other = snapshot(true);
  other.trajectories[1] = shuttle(20, 450.0, false);  // another past
  EXPECT_FALSE(past.move_out(460.0, {1, 1, 0}, {&a, &other}));
  EXPECT_EQ(a.trajectories[0].points().size(), 42u);
  EXPECT_EQ(a.events.size(), 4u);
  EXPECT_EQ(past.points(), 0u);
  EXPECT_TRUE(same(past.before(Scheduler::schedule_of(a)), Scheduler::schedule_of(snapshot(false))));
}

}  // namespace
}  // namespace itplan::test
