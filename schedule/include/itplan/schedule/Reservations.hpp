// Where every robot is at every time, for planning one robot around the
// others (the reservation table of prioritised planning; Silver 2005). A
// robot's reservation is its trajectory and, after its end, standing at its
// last pose forever.
//
// Time is checked on a global grid of step h: a plan is clear when at every
// grid time each pair of robots is more than (s_a + s_b) h / 2 apart, where s
// is the fastest any point of a robot's footprint can move (speed + angular
// speed x bounding radius). Distance changes at most (s_a + s_b) per second,
// so between grid times the footprints never touch: the check is exact in
// continuous time, not sampled. The same bound lets a check skip the grid
// times at which two robots cannot yet have closed the gap between them.
//
// Every robot's motions are in one spatial hash of their swept boxes, so a
// query tests only the robots that come near it, not the whole fleet.
// Not in the paper: the schedule behind Section V's execution times.
#pragma once

#include <itplan/geometry/Footprint.hpp>
#include <itplan/geometry/Motion.hpp>
#include <itplan/schedule/Trajectory.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

namespace itplan::schedule {

struct Mover {
  geometry::Footprint footprint;
  double radius = 0.0;       // bounding radius of the footprint
  double point_speed = 0.0;  // speed + angular speed x radius, m/s
};

// The robot may stand at the pose at every time in [lo, hi]; hi may be infinite.
struct SafeInterval {
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
};

// Whose reservations a query sees: everyone's but the planning robot's own;
// robots in `ignore_tail` are seen only until their trajectories end (they
// are asked to give way afterwards); `alone` sees no one (to find who is in
// the way of the route the robot would take by itself).
struct ReservationView {
  int robot = -1;
  const std::vector<char>* ignore_tail = nullptr;
  bool alone = false;
};

class Reservations {
 public:
  // Every robot stands at its start from t = 0 until it is given a trajectory.
  Reservations(std::vector<Mover> movers, const std::vector<geometry::Pose2>& starts, double time_step);

  // Sets the robot's whole trajectory; what it shares with the one before is
  // kept as indexed, so extending (or restoring a shorter one) costs only the change.
  void reserve(int robot, Trajectory trajectory);
  // Motions that end before `t` are no longer seen by any query: the past
  // of a session that plans nothing before its clock (rmf_traffic's cull).
  // Every answer about times from `t` on is unchanged (safe intervals from
  // `t` on, departures no earlier than `t`); queries stay as fast all day
  // as in its first hour. The horizon only moves forward.
  void forget_before(double t);
  double horizon() const { return horizon_; }
  const Trajectory& reserved(int robot) const { return robots_[robot].trajectory; }
  double time_step() const { return h_; }
  // How many segments queries check the robot's reservation as (its standing tail included).
  std::size_t segment_count(int robot) const { return robots_[robot].segments.size(); }
  std::size_t size() const { return robots_.size(); }
  // Entries in the spatial hash: all, and those of the segments queries use
  // (the rest are stale, left by replaced trajectories until the hash is rebuilt).
  std::size_t hash_entries() const { return entries_; }
  std::size_t live_hash_entries() const { return live_entries_; }

  // The maximal intervals in which the viewer may stand at the pose, in time order.
  std::vector<SafeInterval> safe_intervals(const ReservationView& viewer, const geometry::Pose2& pose) const;

  // The earliest departure in [lo, hi] at which moving from a to b, taking
  // `duration`, meets no one between leaving and arriving; none if there is none.
  std::optional<double> earliest_departure(const ReservationView& viewer, const geometry::Pose2& a,
                                           const geometry::Pose2& b, double duration, double lo, double hi) const;

  // A motion of straight steps (a curve's samples, times from its start) as
  // the next query checks it: a run of steps that no footprint point strays
  // from by more than a quarter of the robot's share of the pair margin
  // becomes one step, checked with that much more clearance (none on a
  // line, where the run is the step). The robot still drives every step.
  struct QueryStep {
    double t;
    geometry::Pose2 pose;
    double slack;  // how far the motion strays from the step ending here, metres
  };
  std::vector<QueryStep> query_steps(int robot, const std::vector<geometry::MotionSample>& steps) const;

  // Whether no one the viewer sees can come near, between t0 and t1, any
  // motion from a to b no longer than `length` (it stays within length / 2
  // of their midpoint): then every departure is clear, the same answer
  // earliest_departure_along gives, without the motion's steps.
  bool none_near(const ReservationView& viewer, const geometry::Pose2& a, const geometry::Pose2& b, double length,
                 double t0, double t1) const;

  // The same as earliest_departure for such a motion, driven without
  // stopping: the earliest departure in [lo, hi] at which no step meets anyone.
  std::optional<double> earliest_departure_along(const ReservationView& viewer, const std::vector<QueryStep>& steps,
                                                 double lo, double hi) const;

  // The robots whose reservations the viewer's trajectory (standing at its end
  // forever) meets, earliest meeting first; with `tails_only`, only meetings
  // with robots standing after their trajectories' ends.
  std::vector<int> robots_met(int robot, const Trajectory& trajectory, bool tails_only) const;

  // Whether `robot` at `pose` is clear of robot `other` at each of `poses`
  // (samples of a route `other` is about to take), with one grid step's
  // travel of `other` to spare between samples.
  bool clear_of(int robot, const geometry::Pose2& pose, int other, const std::vector<geometry::Pose2>& poses) const;
  // Poses along a trajectory's motions, one per grid step of time.
  std::vector<geometry::Pose2> route_samples(const Trajectory& trajectory) const;

 private:
  struct Segment {
    double t0, t1;  // t1 infinite for the standing tail
    geometry::Pose2 a, b;
    bool tail;
    std::uint32_t id;  // unique over the table's life: hash entries of replaced segments go stale
    // How far the robot, driven through the trajectory's points from `from`
    // to the segment's end, strays from the straight motion a -> b: every
    // check keeps this much more clearance. (A car's curve is tens of points.)
    double slack;
    std::uint32_t from;         // the trajectory point the segment starts at
    std::uint32_t entries = 0;  // how many hash entries it has
  };
  struct Booking {
    Trajectory trajectory;
    std::vector<Segment> segments;
  };
  // A segment in the hash: valid while robots_[robot].segments[segment].id == id.
  struct Entry {
    std::uint32_t robot, segment, id;
  };
  struct Box {
    double x0, y0, x1, y1;
  };
  struct Near {
    int robot;
    const Segment* segment;
  };

  // The robot's trajectory's segments from point `from` on, and its standing tail; ids from next_id.
  void append_segments(int robot, const Trajectory& trajectory, std::size_t from, std::uint32_t& next_id,
                       std::vector<Segment>& out) const;
  // Keeps the robot's first `keep` segments and indexes the rest of its trajectory.
  void index(int robot, std::size_t keep);
  // Enters the robot's segment s into the hash.
  void hash_segment(int robot, std::size_t s);
  // The hash again from the live segments only.
  void rehash();
  bool live(const Entry& e) const;
  // Other robots' segments that may come within reach of the box in the time
  // window, by robot and then segment (the order the answers depend on).
  void candidates(int viewer, const Box& box, double t0, double t1, std::vector<Near>& out) const;
  // candidates() without the segments the viewer does not see.
  void seen_near(const ReservationView& viewer, const Box& box, double t0, double t1, std::vector<Near>& out) const;
  // earliest_departure() for robot r among these segments (candidates' order).
  // With `extra` metres more clearance than the pair margin.
  std::optional<double> departure_among(int r, const geometry::Pose2& a, const geometry::Pose2& b, double duration,
                                        double lo, double hi, const std::vector<Near>& near, double extra = 0.0) const;
  class DepartureTrials;  // departure_among's parts (Reservations.cpp)
  bool apart(int r, const geometry::Pose2& pr, int j, const geometry::Pose2& pj, double extra = 0.0) const;
  // The next grid index after k worth testing, given a lower bound on the
  // distance at k and how fast the distance can shrink.
  long long next_test(long long k, double separation, double margin, double closing_speed) const;
  // The lower bound of footprint_separation, exact up to the margin plus `extra`.
  double separation(int r, const geometry::Pose2& pr, int j, const geometry::Pose2& pj, double extra = 0.0) const;
  double margin(int r, int j) const { return 0.5 * h_ * (movers_[r].point_speed + movers_[j].point_speed); }
  std::int64_t key(long cx, long cy) const { return (static_cast<std::int64_t>(cx) << 32) ^ (cy & 0xffffffffL); }

  std::vector<Mover> movers_;
  std::vector<Booking> robots_;
  std::unordered_map<std::int64_t, std::vector<Entry>> cells_;  // swept boxes, grown by the robot's radius
  std::vector<Entry> big_;                                      // segments too large to hash, scanned by every query
  // Before the horizon (and not a tail): in no query, out of the hash.
  bool past(const Segment& s) const { return !s.tail && s.t1 < horizon_; }
  // Steps the robot's first_current_ over its segments now in the past.
  void pass_past(int robot);

  std::vector<std::size_t> first_current_;  // by robot: its segments before this one are past
  double horizon_ = -std::numeric_limits<double>::infinity();
  std::uint32_t next_id_ = 0;
  std::size_t entries_ = 0, live_entries_ = 0;  // in cells_ and big_: all, and those of current segments
  double h_;
  double cell_;
  double reach_;  // the largest radius plus the largest pair margin: how far a query looks
};

// The grid step that keeps the pair margin within `resolution` metres.
double schedule_time_step(const std::vector<Mover>& movers, double resolution);

}  // namespace itplan::schedule
