#include <itplan/schedule/Schedule.hpp>

#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace itplan::schedule {
namespace {

using core::kInf;
// Attempts at one task's chain: the first, and one more per hand-off whose
// giver must wait longer for its receiver.
constexpr int kMaxChainAttempts = 4;
// How early (seconds) a receiver may come to a hand-off before the payload.
constexpr double kJustInTimeSlack = 3.0;
// Metres between a parked robot's bounding circle and one at a hand-off place.
constexpr double kParkingSpare = 0.5;

std::vector<geometry::Pose2> poses_of(const graph::Roadmap& roadmap, const std::vector<graph::VertexId>& ids) {
  std::vector<geometry::Pose2> out;
  for (const auto v : ids) out.push_back(roadmap.vertex(v).pose);
  return out;
}

std::string where(const geometry::Pose2& p) { return geometry::to_string(p); }

// The time a trajectory spends standing before t.
double waiting_before(const Trajectory& trajectory, double t) {
  double waited = 0.0;
  const auto& pts = trajectory.points();
  for (std::size_t i = 1; i < pts.size() && pts[i - 1].t < t; ++i)
    if (pts[i - 1].pose == pts[i].pose) waited += std::min(pts[i].t, t) - pts[i - 1].t;
  return waited;
}

// When a leg has done what it is for: its carry's end, or where it parks.
double arrival(const LegResult& leg) { return leg.carried.empty() ? leg.trajectory.end_time() : leg.exit; }

std::string names_of(const std::vector<int>& robots, const std::vector<std::string>& names) {
  std::string out;
  for (const int r : robots) out += (out.empty() ? "" : ", ") + names[r];
  return out;
}

// The table for a fleet standing at its starts, its time step from the same movers.
Reservations reservations_for(std::vector<Mover> movers, std::vector<geometry::Pose2> starts, double resolution) {
  const double step = schedule_time_step(movers, resolution);
  return Reservations(std::move(movers), starts, step);
}

}  // namespace

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::pickup:
      return "pickup";
    case EventKind::handoff:
      return "handoff";
    case EventKind::dropoff:
      return "dropoff";
  }
  return "unknown";
}

std::vector<Mover> movers_of(const std::vector<geometry::AgentType>& types, const std::vector<int>& robot_types) {
  std::vector<Mover> out;
  for (const int t : robot_types) {
    const auto& type = types[t];
    const double radius = geometry::bounding_radius(type.footprint);
    out.push_back({type.footprint, radius, type.speed + type.angular_speed * radius});
  }
  return out;
}

RobotUse robot_use(const Schedule& schedule, int robot) {
  RobotUse use;
  const auto& pts = schedule.robots[robot].points();
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i - 1].pose != pts[i].pose) {
      use.moving += pts[i].t - pts[i - 1].t;
      use.finished = std::max(use.finished, pts[i].t);
    }
  }
  for (const auto& e : schedule.events) {
    if (e.robot != robot && e.to != robot) continue;
    if (e.kind == EventKind::handoff) use.handing += e.duration;
    use.finished = std::max(use.finished, e.time + e.duration);
  }
  return use;
}

Scheduler::Scheduler(graph::Roadmap& roadmap, const std::vector<geometry::AgentType>& types,
                     std::vector<int> robot_types, std::vector<graph::VertexId> robot_vertices, double resolution,
                     graph::EdgeValidator& validator)
    : roadmap_(roadmap),
      types_(types),
      robot_types_(std::move(robot_types)),
      parked_(std::move(robot_vertices)),
      validator_(validator),
      reservations_(reservations_for(movers_of(types, robot_types_), poses_of(roadmap, parked_), resolution)),
      resolution_(resolution) {
  immovable_.assign(parked_.size(), 0);
  for (graph::VertexId v = 0; v < roadmap.num_vertices(); ++v)
    if (roadmap.vertex(v).role == graph::VertexRole::interaction) handoff_places_.push_back(roadmap.vertex(v).pose);
  for (const auto& m : movers_of(types, robot_types_)) largest_radius_ = std::max(largest_radius_, m.radius);
}

LegRequest Scheduler::request_for(int robot) const {
  LegRequest r;
  r.view.robot = robot;
  r.curves = &curves_;
  r.type = &types_[robot_types_[robot]];
  r.start = parked_[robot];
  r.start_time = free_at(robot);
  r.resolution = resolution_;
  // Parked clear of where any robot stands to hand over, with room to spare.
  r.handoff_places = &handoff_places_;
  r.clearance = geometry::bounding_radius(r.type->footprint) + largest_radius_ + kParkingSpare;
  return r;
}

Scheduler::Distances Scheduler::carry_distances(int robot, graph::VertexId target, graph::VertexId from, double reach,
                                                const core::StopCondition& stop) {
  if (!detours_) return nullptr;
  // Reversible motions (holonomic, Reeds-Shepp) take as long either way,
  // so distances from the target are distances to it; a Dubins car's way
  // back is another curve, so its distances are found toward the target.
  const graph::Toward toward = types_[robot_types_[robot]].reversible() ? graph::Toward::away : graph::Toward::source;
  return guides_.to(target, toward, from, reach, stop);
}

void Scheduler::forget_distances_of(const std::vector<search::Subtask>& subtasks) { guides_.forget_ends_of(subtasks); }

void Scheduler::commit(int robot, const LegResult& leg) {
  Trajectory t = reservations_.reserved(robot);
  t.extend(leg.trajectory);
  reservations_.reserve(robot, std::move(t));
  parked_[robot] = leg.end;
  ++stats_.legs;
  stats_.expansions += leg.expansions;
}

double Scheduler::free_to_stand(int robot, graph::VertexId v, double from, double stay) const {
  const std::vector<char> soft = standing_aside(robot, -1);
  for (const SafeInterval& in : reservations_.safe_intervals({robot, &soft}, roadmap_.vertex(v).pose)) {
    const double t = std::max(from, in.lo);
    if (t + stay <= in.hi) return t;
  }
  return kInf;
}

void Scheduler::set_immovable(int robot, bool on) {
  if (robot < 0 || robot >= static_cast<int>(immovable_.size()))
    throw UsageError("Scheduler::set_immovable: no such robot");
  immovable_[robot] = on;
}

std::vector<char> Scheduler::standing_aside(int robot, int holding) const {
  std::vector<char> soft(reservations_.size(), 1);
  for (std::size_t r = 0; r < soft.size(); ++r) soft[r] = !immovable_[r];
  soft[robot] = 0;
  if (holding >= 0) soft[holding] = 0;
  return soft;
}

std::vector<int> Scheduler::in_the_way_of(int robot, const LegRequest& request, const core::StopCondition& stop) {
  LegRequest alone = request;
  alone.view = {robot, nullptr, true};
  const LegResult route = plan_leg(roadmap_, reservations_, alone, validator_, stop);
  if (!route.found) return {};
  Trajectory whole = reservations_.reserved(robot);
  whole.extend(route.trajectory);
  return reservations_.robots_met(robot, whole, false);
}

void Scheduler::give_way(int robot, const LegResult& route, const std::vector<int>& in_the_way,
                         const core::StopCondition& stop) {
  const std::vector<geometry::Pose2> samples = reservations_.route_samples(route.trajectory);
  for (const int other : in_the_way) {
    if (immovable_[other]) continue;
    LegRequest aside = request_for(other);
    aside.keep_off = samples;
    aside.keep_off_robot = robot;
    const LegResult moved = plan_leg(roadmap_, reservations_, aside, validator_, stop);
    if (!moved.found) return;
    commit(other, moved);
    ++stats_.give_ways;
  }
}

LegResult Scheduler::committed(int robot, LegResult leg, long& way) {
  commit(robot, leg);
  ++way;
  return leg;
}

// The ways a leg may be committed, tried in this order (each counted in
// ScheduleStats::ways when it is the one taken): the route planned as if the
// robots standing about were not there, when it meets none of them (clear);
// they move off it and then it meets no one (given way); a way round them or
// waiting that arrives as soon (around); planned again with them moved off,
// when quicker than round (replanned); the way round however slow (slow
// around); the route, with them dodging it as it comes (dodged).
LegResult Scheduler::commit_leg(int robot, LegRequest request, int holding, const std::vector<std::string>& names,
                                Failure& why, const core::StopCondition& stop, const LegResult* planned_through) {
  const std::vector<char> soft = standing_aside(robot, holding);
  LegRequest through = request;
  through.view = {robot, &soft};
  request.view = {robot, nullptr};
  const auto no_way = [&] {
    why.message = "robot " + names[robot] + " finds no way from " + where(roadmap_.vertex(request.start).pose) +
                  " around the motions planned before it";
    why.blockers = in_the_way_of(robot, request, stop);
    why.robot = robot;
    if (!why.blockers.empty()) why.message += " (in its way: " + names_of(why.blockers, names) + ")";
  };
  LegResult route = planned_through ? *planned_through : plan_leg(roadmap_, reservations_, through, validator_, stop);
  if (!route.found) {
    no_way();
    return route;
  }
  Trajectory whole = reservations_.reserved(robot);
  whole.extend(route.trajectory);
  std::vector<int> in_the_way;
  for (const int other : reservations_.robots_met(robot, whole, true))
    if (soft[other]) in_the_way.push_back(other);
  if (in_the_way.empty()) return committed(robot, route, stats_.ways.clear);
  // Given way: their short moves alone, rather than a search of the whole
  // leg again, make the route the quickest way around everyone (it was the
  // quickest with fewer robots to avoid).
  Snapshot before = save();
  const long give_ways = stats_.give_ways;
  give_way(robot, route, in_the_way, stop);
  if (reservations_.robots_met(robot, whole, false).empty()) return committed(robot, route, stats_.ways.given_way);
  Snapshot given_way = save();
  const long given = stats_.give_ways;
  restore(before);
  stats_.give_ways = give_ways;
  // Around, searched only as far as the route arrives: where there is no
  // such way, an unbounded search would visit every state the robot can reach.
  LegRequest as_quick = request;
  as_quick.arrive_by = arrival(route);
  LegResult around = plan_leg(roadmap_, reservations_, as_quick, validator_, stop);
  if (around.found && arrival(around) <= arrival(route)) return committed(robot, around, stats_.ways.around);
  // Replanned with them moved off the route, if quicker than going round.
  restore(std::move(given_way));
  stats_.give_ways = given;
  LegRequest quicker = request;
  if (around.found) quicker.arrive_by = arrival(around);
  LegResult leg = plan_leg(roadmap_, reservations_, quicker, validator_, stop);
  if (leg.found && (!around.found || arrival(leg) < arrival(around)))
    return committed(robot, leg, stats_.ways.replanned);
  // Slow around: the way round however slow, searched in full only now.
  if (!around.found && !leg.found) {
    Snapshot moved_aside = save();
    restore(before);
    around = plan_leg(roadmap_, reservations_, request, validator_, stop);
    if (!around.found) restore(std::move(moved_aside));
  }
  if (around.found) {
    restore(std::move(before));
    stats_.give_ways = give_ways;
    return committed(robot, around, stats_.ways.slow_around);
  }
  // Dodged: the route, and they dodge it as it comes.
  leg = plan_leg(roadmap_, reservations_, through, validator_, stop);
  if (!leg.found) {
    no_way();
    return leg;
  }
  commit(robot, leg);
  if (!let_them_dodge(robot, soft, names, why, stop)) {
    leg.found = false;
    return leg;
  }
  ++stats_.ways.dodged;
  return leg;
}

bool Scheduler::let_them_dodge(int robot, const std::vector<char>& soft, const std::vector<std::string>& names,
                               Failure& why, const core::StopCondition& stop) {
  for (const int other : reservations_.robots_met(robot, reservations_.reserved(robot), true)) {
    if (!soft[other]) continue;
    const geometry::Pose2 at = reservations_.reserved(other).end_pose();
    LegResult moved = plan_leg(roadmap_, reservations_, request_for(other), validator_, stop);
    if (!moved.found) {
      why.message = "robot " + names[other] + " stands in the way of robot " + names[robot] + " at " + where(at) +
                    " and finds nowhere to give way to: " +
                    (moved.reached <= 1 ? std::string("it cannot stay where it stands until it could leave")
                                        : "none of the " + std::to_string(moved.reached) +
                                              " roadmap poses it can reach in time is one to stay at for good (off "
                                              "the routes planned through it, clear of the hand-off places)");
      why.blockers = {other};
      why.robot = robot;
      return false;
    }
    commit(other, moved);
    ++stats_.give_ways;
  }
  return true;
}

LegResult Scheduler::commit_receiving_leg(int robot, const LegRequest& request, int holding,
                                          const std::vector<std::string>& names, Failure& why,
                                          const core::StopCondition& stop) {
  // Long before the payload is there, it first tries leaving in time for
  // its drive (straight, or over the roadmap where the approach's distances
  // know it): kept when it is there by then, or within the slack it was
  // meant to spare (the giver waits that much longer at most; finding the
  // exact departure instead takes three more searches of the leg). (A probe
  // leaving at once would search every place it could wait at on the way:
  // with a backlog, most of the layer.)
  const geometry::Pose2& at = roadmap_.vertex(request.start).pose;
  const geometry::Pose2& to = roadmap_.vertex(request.carry.front()).pose;
  double drive = std::hypot(at.x - to.x, at.y - to.y) / request.type->speed;
  if (const auto* d = request.approach_distances; d && d->covers(request.start))
    drive = std::max(drive, d->bound(request.start));  // over the roadmap, where known
  const double late_start = request.ready - drive - kJustInTimeSlack;
  if (late_start > request.start_time + kJustInTimeSlack) {
    Snapshot before = save();
    LegRequest later = request;
    later.start_time = late_start;
    Failure ignored;
    LegResult leg = commit_leg(robot, later, holding, names, ignored, stop);
    if (leg.found && leg.entry <= request.ready + kJustInTimeSlack) return leg;
    restore(std::move(before));
  }
  // How long would it wait on the way, leaving at once? (As if the robots
  // standing about gave way, as commit_leg first tries.)
  const std::vector<char> soft = standing_aside(robot, holding);
  LegRequest probe = request;
  probe.view = {robot, &soft};
  const LegResult first = plan_leg(roadmap_, reservations_, probe, validator_, stop);
  const double early = first.found ? waiting_before(first.trajectory, first.entry) : 0.0;
  if (early > kJustInTimeSlack) {
    // It stays where it stands and leaves that much later, rather than
    // waiting at the hand-off place, which others may need before.
    Snapshot before = save();
    LegRequest later = request;
    later.start_time += early - kJustInTimeSlack;
    Failure ignored;
    LegResult leg = commit_leg(robot, later, holding, names, ignored, stop);
    if (leg.found) return leg;
    restore(std::move(before));
  }
  // Leaving at once: its first try is the probe.
  return commit_leg(robot, request, holding, names, why, stop, &first);
}

std::optional<Scheduler::Failure> Scheduler::add_chain(int task, const std::vector<search::Subtask>& subtasks,
                                                       const std::vector<double>& hold_until,
                                                       const std::vector<std::string>& names,
                                                       const core::StopCondition& stop) {
  int giver = -1;
  double giver_arrival = 0.0, giver_limit = kInf;
  std::vector<std::vector<graph::VertexId>> carried;
  for (std::size_t k = 0; k < subtasks.size(); ++k) {
    const search::Subtask& s = subtasks[k];
    const int robot = s.robot;
    const bool last = k + 1 == subtasks.size();
    LegRequest req = request_for(robot);
    req.carry = s.vertices;
    // Guided over twice the carry's time from its end, and twice the drive to its start.
    const Distances to_end = carry_distances(robot, s.vertices.back(), graph::kNone, s.duration, stop);
    const Distances to_start = carry_distances(robot, s.vertices.front(), parked_[robot], 0.0, stop);
    req.carry_distances = to_end.get();
    req.approach_distances = to_start.get();
    double handoff_cost = 0.0;
    // No pickup before the payload is released (the robot comes no sooner).
    if (k == 0 && task >= 0 && static_cast<std::size_t>(task) < releases_.size()) req.ready = releases_[task];
    if (k > 0) {
      handoff_cost = subtasks[k - 1].handoff->cost;
      req.ready = giver_arrival;
      req.dwell = handoff_cost;
      req.latest_entry = giver_limit - handoff_cost;
    }
    if (!last) {
      req.hold = s.handoff->cost;
      req.hold_until = hold_until[k];
      req.park = false;
    }
    Failure why;
    // A receiver, or a pickup not yet released, leaves just in time: an
    // online session may still give a task whose robot has not left another.
    const bool just_in_time = k > 0 || req.ready > req.start_time;
    const LegResult leg = just_in_time ? commit_receiving_leg(robot, req, giver, names, why, stop)
                                       : commit_leg(robot, req, giver, names, why, stop);
    if (!leg.found) {
      Failure f = why;
      f.message = "subtask " + std::to_string(k) + ": " + f.message;
      if (k > 0 && std::isfinite(req.latest_entry)) {
        // Perhaps the giver left too early: how late would this robot come?
        LegRequest late = req;
        late.latest_entry = kInf;
        const std::vector<char> soft = standing_aside(robot, giver);
        late.view = {robot, &soft};
        const LegResult probe = plan_leg(roadmap_, reservations_, late, validator_, stop);
        if (probe.found) {
          f.hold_index = static_cast<int>(k) - 1;
          f.hold_until = probe.handoff + handoff_cost + reservations_.time_step();
        }
      }
      return f;
    }
    if (k == 0) {
      events_.push_back({leg.entry, task, EventKind::pickup, robot});
    } else {
      events_.push_back(
          {leg.handoff, task, EventKind::handoff, giver, robot, handoff_cost, subtasks[k - 1].handoff->placement});
      // The giver stands through the hand-off, then finds a place to stay;
      // the receiver, waiting at its next hand-off, does not give way to it.
      LegRequest after = request_for(giver);
      after.start_time = leg.handoff + handoff_cost;
      Failure why_after;
      if (!commit_leg(giver, after, last ? -1 : robot, names, why_after, stop).found) {
        why_after.message = "after the hand-off of subtask " + std::to_string(k - 1) + ": " + why_after.message;
        return why_after;
      }
    }
    carried.push_back(leg.carried);
    if (last) {
      events_.push_back({leg.exit, task, EventKind::dropoff, robot});
      carried_.emplace_back(task, std::move(carried));
    } else {
      giver = robot;
      giver_arrival = leg.exit;
      giver_limit = leg.exit_hold_limit;
    }
  }
  return std::nullopt;
}

double Scheduler::dropoff_of(int task) const {
  for (const auto& e : events_)
    if (e.task == task && e.kind == EventKind::dropoff) return e.time;
  return -1.0;
}

std::vector<std::vector<graph::VertexId>> Scheduler::carried_of(int task) const {
  for (const auto& [t, paths] : carried_)
    if (t == task) return paths;
  return {};
}

Scheduler::Snapshot Scheduler::save() const {
  Snapshot s{{}, parked_, events_, carried_};
  for (std::size_t r = 0; r < reservations_.size(); ++r)
    s.trajectories.push_back(reservations_.reserved(static_cast<int>(r)));
  return s;
}

void Scheduler::restore(Snapshot snapshot) {
  if (snapshot.trajectories.size() != reservations_.size())
    throw UsageError("Scheduler::restore: another fleet's snapshot");
  // The table re-indexes only what differs from the snapshot.
  for (std::size_t r = 0; r < reservations_.size(); ++r)
    reservations_.reserve(static_cast<int>(r), std::move(snapshot.trajectories[r]));
  parked_ = std::move(snapshot.parked);
  events_ = std::move(snapshot.events);
  carried_ = std::move(snapshot.carried);
}

std::optional<ScheduleFailure> Scheduler::add_task(int task, const std::vector<search::Subtask>& subtasks,
                                                   const std::vector<std::string>& names,
                                                   const core::StopCondition& stop) {
  std::vector<double> hold_until(subtasks.size(), 0.0);
  ScheduleFailure failed;
  for (int attempt = 0; attempt < kMaxChainAttempts; ++attempt) {
    Snapshot before = save();
    std::optional<Failure> failure;
    try {
      failure = add_chain(task, subtasks, hold_until, names, stop);
    } catch (const core::Stopped&) {
      restore(std::move(before));  // a task is scheduled whole or not at all
      throw;
    }
    if (!failure) return std::nullopt;
    restore(std::move(before));
    failed = *failure;
    if (failure->hold_index < 0 || hold_until[failure->hold_index] >= failure->hold_until) break;
    hold_until[failure->hold_index] = failure->hold_until;
  }
  failed.message = "no collision-free schedule: " + failed.message;
  return failed;
}

Schedule Scheduler::schedule_of(Snapshot snapshot) {
  Schedule s;
  s.robots = std::move(snapshot.trajectories);
  s.events = std::move(snapshot.events);
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const ScheduleEvent& a, const ScheduleEvent& b) { return a.time < b.time; });
  for (const auto& e : s.events)
    if (e.kind == EventKind::dropoff) s.makespan = std::max(s.makespan, e.time);
  return s;
}

Schedule Scheduler::schedule() const {
  Schedule s;
  for (std::size_t r = 0; r < reservations_.size(); ++r)
    s.robots.push_back(reservations_.reserved(static_cast<int>(r)));
  return schedule_of({std::move(s.robots), {}, events_, {}});
}

}  // namespace itplan::schedule
