// What an online session will never plan around again, kept apart from its
// scheduler: each robot's points long before the clock and the committed
// tasks' events. Without this, every copy of the schedule (a checkpoint per
// task not begun, a snapshot per leg tried) copies the whole day so far, and
// a replanning slows as the day goes on; with it, a copy costs what is still
// live. The session's plan and history put the two back together.
#pragma once

#include <itplan/schedule/Schedule.hpp>

#include <cstddef>
#include <functional>
#include <vector>

namespace itplan::planner {

class SessionPast {
 public:
  // Moves out of every snapshot (the session's checkpoints and the
  // scheduler's live state, which share their past) each robot's points
  // before the last two at or before `horizon` (so that what is appended
  // later merges with its waits as before), and the events and carried
  // paths of the tasks `committed` marks. Does so only when that is at
  // least half of the points, and only when every snapshot holds the same
  // points there as the first (else changes nothing and returns false).
  bool move_out(double horizon, const std::vector<char>& committed,
                const std::vector<schedule::Scheduler::Snapshot*>& snapshots);
  // Whether move_out would move anything of `reference` (its first
  // snapshot), so that a caller copies the others only then.
  bool worth_moving(double horizon, const schedule::Scheduler::Snapshot& reference) const;
  // `live` (of the scheduler or a checkpoint) with the past before it.
  schedule::Schedule before(schedule::Schedule live) const;
  // `live` with the archived events from `from` on, not the points: what is
  // still to happen from there (an execution of the live part).
  schedule::Schedule events_from(schedule::Schedule live, double from) const;
  // Gives the archived events the times `time_of` returns (what was to
  // come moved: a fault), dropping those it gives a time below 0 (they
  // will not happen).
  void retime(const std::function<double(const schedule::ScheduleEvent&)>& time_of);
  // Points moved out so far.
  std::size_t points() const { return points_moved_; }

 private:
  // Per robot, how many of the reference's points go: all but the last two
  // at or before the horizon; empty when too few would.
  static std::vector<std::size_t> cuts(double horizon, const schedule::Scheduler::Snapshot& reference);

  std::vector<std::vector<schedule::TimedPose>> points_;  // per robot
  std::vector<schedule::ScheduleEvent> events_;           // in the order they were scheduled
  std::size_t points_moved_ = 0;
};

}  // namespace itplan::planner
