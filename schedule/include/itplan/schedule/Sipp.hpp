// One robot's leg, planned around everyone else's reservations by safe
// interval path planning (SIPP; Phillips and Likhachev, ICRA 2011): A* over
// (vertex, safe interval) states whose cost is the earliest arrival time;
// waiting is free within a safe interval.
//
// A leg has up to three phases, searched as one graph so that the first
// phases leave time for the later ones:
//   approach  drive on the type's roadmap to the first vertex of `carry`;
//   carry     follow `carry` (the subtask's path), waiting where needed,
//             or, with `carry_distances`, leave it for the layer's roadmap
//             and come back to it, to go round or pass robots in the way
//             (the leg's `carried` says what it drove: the caller writes
//             that as the subtask's path);
//   park      drive on the roadmap to the nearest pose where it may stay
//             forever, off the templates' poses and clear of the hand-off
//             places (they are shared: a robot staying there would make
//             every later hand-off wait for it).
// Between approach and carry the robot picks up or receives the payload.
// Roadmap edges are validated lazily, as in the task search: the leg found is
// checked, and the search repeats without the edges found invalid.
// Not in the paper: the schedule behind Section V's execution times.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/AgentType.hpp>
#include <itplan/graph/DistanceFront.hpp>
#include <itplan/graph/LazySearch.hpp>
#include <itplan/graph/Roadmap.hpp>
#include <itplan/schedule/Reservations.hpp>

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace itplan::schedule {

// The curves between roadmap vertices as reservation queries check them
// (Reservations::query_steps), kept across the legs of a schedule: a leg's
// search tries far more curves than it drives, and the next leg tries them
// again. Keyed by type and vertex pair: for one roadmap (whose vertices keep
// their poses) and one resolution. Bounded: emptied when it holds kMaxCurves.
class CurveCache {
 public:
  static constexpr std::size_t kMaxCurves = 1 << 17;
  // The steps of `type`'s curve from a to b for `robot` (one of that type).
  const std::vector<Reservations::QueryStep>& checked(const Reservations& reservations, int robot,
                                                      const geometry::AgentType& type, const geometry::Pose2& from,
                                                      const geometry::Pose2& to, graph::VertexId a, graph::VertexId b,
                                                      double resolution);

 private:
  std::unordered_map<const geometry::AgentType*,
                     std::unordered_map<std::uint64_t, std::vector<Reservations::QueryStep>>>
      curves_;
  std::size_t size_ = 0;
};

struct LegRequest {
  ReservationView view;
  // Where the leg keeps the curves it checks; null: the leg's own.
  CurveCache* curves = nullptr;
  const geometry::AgentType* type = nullptr;
  // A curve (a type with a turning radius) is driven as straight steps this
  // long at most (geometry::motion_samples); the trajectory holds each step.
  double resolution = 0.1;
  graph::VertexId start = graph::kNone;
  double start_time = 0.0;
  // The path to carry along; empty for a leg that only parks.
  std::vector<graph::VertexId> carry;
  // Seconds from roadmap vertices to carry's last over the robot's layer,
  // at least (graph::DistanceFront::bound; infinite where it does not
  // reach): the carry may then leave the path on the roadmap and come back
  // to it, and these guide that search. Null: the carry follows the path.
  const graph::DistanceFront* carry_distances = nullptr;
  // The same to carry's first vertex, for the approach's search; null: straight-line times only.
  const graph::DistanceFront* approach_distances = nullptr;
  // Receiving: the payload is there from `ready`; the hand-off then lasts
  // `dwell`; the robot must arrive no later than `latest_entry`.
  double ready = 0.0;
  double dwell = 0.0;
  double latest_entry = std::numeric_limits<double>::infinity();
  // Handing on at the end of `carry`: the robot must be able to stand there
  // for `hold` seconds after arriving, and at least until `hold_until`.
  double hold = 0.0;
  double hold_until = 0.0;
  // Whether the leg ends by parking (true) or at the end of `carry`.
  bool park = true;
  // Wanted only if it arrives by then (at the end of `carry`, or parked
  // when it carries nothing): the search gives up on states that cannot,
  // so a leg tried against a better one fails fast instead of searching
  // every state it can reach.
  double arrive_by = std::numeric_limits<double>::infinity();
  // Parking: also clear of robot `keep_off_robot` at every one of these poses
  // (the route it is about to take; a robot giving way leaves it).
  std::vector<geometry::Pose2> keep_off;
  int keep_off_robot = -1;
  // Parking: off the templates' poses and at least `clearance` from each of
  // these (the hand-off places, which others will need) where the robot can
  // reach such a place; else anywhere it may stay.
  const std::vector<geometry::Pose2>* handoff_places = nullptr;
  double clearance = 0.0;
};

struct LegResult {
  bool found = false;
  Trajectory trajectory;               // from (start, start_time)
  double entry = 0.0;                  // arrival at the first vertex of `carry`
  double handoff = 0.0;                // when receiving starts: max(entry, ready)
  double exit = 0.0;                   // arrival at the last vertex of `carry`
  double exit_hold_limit = 0.0;        // how long the robot may stand there (end of its safe interval)
  graph::VertexId end = graph::kNone;  // where the leg ends
  // The vertices driven while carrying, first to last, without repeats:
  // `carry` unless the search left it.
  std::vector<graph::VertexId> carried;
  long expansions = 0;
  std::size_t reached = 0;  // roadmap poses the (last) search reached, found or not
};

LegResult plan_leg(graph::Roadmap& roadmap, const Reservations& reservations, const LegRequest& request,
                   graph::EdgeValidator& validator, const core::StopCondition& stop);

}  // namespace itplan::schedule
