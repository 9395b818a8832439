#include <itplan/schedule/Sipp.hpp>

#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

namespace itplan::schedule {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Arrival times equal up to the rounding of departure plus duration.
constexpr double kSameTime = 1e-9;

// detour: carrying off the path, on the layer's roadmap (LegRequest::carry_distances).
enum Phase : std::uint8_t { approach, carry, park, detour };

struct State {
  Phase phase;
  std::uint32_t node;      // roadmap vertex (approach, park, detour) or index into carry
  std::uint32_t interval;  // index into the node's safe intervals
  double g;                // earliest arrival
  int parent = -1;
  double depart = 0.0;  // when it left the parent; the parent's pose until then
  bool moved = false;   // reached by a motion (else by a change of phase at one pose)
  bool closed = false;
  bool on_roadmap = false;  // reached by the roadmap edge `via` (else along the carried path)
  graph::Edge via{};
};

struct Open {
  double f;
  double ahead;  // among equal f the one with the least driving still ahead
  long order;    // then first pushed first, for reproducible results
  int state;
  bool operator>(const Open& o) const {
    if (f != o.f) return f > o.f;
    if (ahead != o.ahead) return ahead > o.ahead;
    return order > o.order;
  }
};

class LegSearch {
 public:
  LegSearch(const graph::Roadmap& roadmap, const Reservations& reservations, const LegRequest& request,
            const core::StopCondition& stop)
      : roadmap_(roadmap),
        reservations_(reservations),
        req_(request),
        stop_(stop),
        curves_(request.curves ? request.curves : &own_curves_) {
    const auto& c = req_.carry;
    rest_.assign(c.size(), 0.0);
    for (std::size_t i = c.size(); i-- > 1;)
      rest_[i - 1] = rest_[i] + geometry::motion_duration(*req_.type, pose(c[i - 1]), pose(c[i]));
    if (req_.carry_distances) {
      // A detour that comes back to the path goes on along it from there.
      for (std::size_t i = 0; i < c.size(); ++i) on_path_[c[i]] = static_cast<std::uint32_t>(i);
      for (std::size_t i = 0; i < c.size(); ++i) rest_[i] = std::min(rest_[i], to_end(c[i]));
    }
    if (!c.empty()) {
      // The soonest each safe interval at the hand-off pose lets the payload
      // be taken over: once every such taking over has been reached that
      // soon, no approach can improve any (approach_over_).
      for (const SafeInterval& in : intervals(c.front())) {
        const double done = std::max(req_.ready, in.lo) + req_.dwell;
        const bool possible = done <= in.hi && in.lo <= req_.latest_entry;
        soonest_taken_.push_back(possible ? done : -kInfinity);
        if (possible) ++entries_to_reach_;
      }
    }
  }

  // The roadmap edges of the leg found.
  const std::vector<graph::Edge>& edges() const { return edges_; }

  LegResult run() {
    LegResult result;
    const Phase first = req_.carry.empty() ? park : approach;
    const auto& start_intervals = intervals(req_.start);
    int start_interval = -1;
    for (std::size_t i = 0; i < start_intervals.size(); ++i)
      if (start_intervals[i].lo <= req_.start_time && req_.start_time <= start_intervals[i].hi)
        start_interval = static_cast<int>(i);
    if (start_interval < 0) return result;
    push(first, req_.start, static_cast<std::uint32_t>(start_interval), req_.start_time, -1, req_.start_time, false);
    while (!open_.empty()) {
      result.reached = cache_.size();
      const Open top = open_.top();
      open_.pop();
      State& s = states_[top.state];
      if (s.closed || top.f > estimate(s).f + 1e-12) continue;
      if (s.phase == approach && approach_over_) continue;
      s.closed = true;
      // Every expansion: a car's expansion computes its neighbours' dense curves.
      ++result.expansions;
      stop_.check();
      const int id = top.state;
      if (is_goal(s)) return finish(id, result);
      expand(id);
    }
    result.reached = cache_.size();
    return result;
  }

 private:
  const geometry::Pose2& pose(graph::VertexId v) const { return roadmap_.vertex(v).pose; }
  // The type's curve from a to b as reservation queries check it.
  const std::vector<Reservations::QueryStep>& checked(graph::VertexId a, graph::VertexId b) {
    return curves_->checked(reservations_, req_.view.robot, *req_.type, pose(a), pose(b), a, b, req_.resolution);
  }
  // A car's earliest departure from a to b in [lo, hi]; its curve's steps
  // only when someone may come near it (a curve is no longer than its
  // duration at full speed).
  std::optional<double> departure_along(graph::VertexId a, graph::VertexId b, double duration, double lo, double hi) {
    if (lo > hi) return std::nullopt;
    // Past the curve's end by a nanosecond of rounding in its duration.
    if (reservations_.none_near(req_.view, pose(a), pose(b), duration * req_.type->speed, lo,
                                hi + duration * (1.0 + 1e-9) + 1e-9))
      return lo;
    return reservations_.earliest_departure_along(req_.view, checked(a, b), lo, hi);
  }
  graph::VertexId vertex(const State& s) const { return s.phase == carry ? req_.carry[s.node] : s.node; }
  // Carrying from v to the end of the path over the layer's roadmap, at least; infinite off it
  // (and for vertices added to the roadmap since the distances were found).
  double to_end(graph::VertexId v) const {
    const graph::DistanceFront& d = *req_.carry_distances;
    return d.covers(v) ? d.bound(v) : std::numeric_limits<double>::infinity();
  }

  const std::vector<SafeInterval>& intervals(graph::VertexId v) {
    auto it = cache_.find(v);
    if (it == cache_.end()) it = cache_.emplace(v, reservations_.safe_intervals(req_.view, pose(v))).first;
    return it->second;
  }

  // A lower bound on the time from v to carry's first vertex: the straight line's.
  double straight_to_carry(graph::VertexId v) const {
    const auto& p = pose(v);
    const auto& q = pose(req_.carry.front());
    return std::hypot(p.x - q.x, p.y - q.y) / req_.type->speed;
  }
  // The time from v to carry's first vertex over the roadmap, where its
  // distances are known: a guide, not a bound (vertices and edges added for
  // later tasks may make a way quicker than when the distances were found).
  double drive_to_carry(graph::VertexId v) const {
    double drive = straight_to_carry(v);
    if (const auto* d = req_.approach_distances; d && d->covers(v)) drive = std::max(drive, d->bound(v));
    return drive;
  }

  // When the state's leg can reach its goal at the earliest (A*'s f), and
  // the driving still ahead of it, at least (up to drive_to_carry's and
  // to_end's distances). A receiver enters no earlier than the payload is
  // there (move's not_before), so every approach state that could wait for
  // it is as good: among them the one with the least driving ahead goes
  // first, and the search goes straight there and waits, rather than
  // everywhere it could be in time.
  struct Estimate {
    double f, ahead;
  };
  Estimate estimate(const State& s) const {
    if (req_.carry.empty()) return {s.g, 0.0};
    switch (s.phase) {
      case approach: {
        const double drive = drive_to_carry(s.node);
        return {std::max(s.g + drive, req_.ready) + req_.dwell + rest_.front(), drive + rest_.front()};
      }
      case carry:
        return {s.g + rest_[s.node], rest_[s.node]};
      case detour:
        return {s.g + to_end(s.node), to_end(s.node)};
      case park:
        return {s.g, 0.0};
    }
    return {s.g, 0.0};
  }

  bool may_stay(graph::VertexId v) const {
    if (!req_.handoff_places) return true;
    const graph::VertexData& data = roadmap_.vertex(v);
    if (data.role == graph::VertexRole::interaction || data.role == graph::VertexRole::template_vertex) return false;
    for (const auto& p : *req_.handoff_places)
      if (std::hypot(p.x - data.pose.x, p.y - data.pose.y) < req_.clearance) return false;
    return true;
  }

  // A receiver waiting for the payload ties every approach state that is in
  // time (A*'s f is the payload's arrival for all of them): when the taking
  // over is delayed after that, the search would visit each place it could
  // wait at, though none can take over sooner than those already found.
  void note_taken_over(std::uint32_t interval, double g) {
    if (interval >= soonest_taken_.size() || g > soonest_taken_[interval] + kSameTime) return;
    soonest_taken_[interval] = -kInfinity;  // counted once
    approach_over_ = --entries_to_reach_ == 0;
  }

  bool last_carry(const State& s) const { return s.phase == carry && s.node + 1 == req_.carry.size(); }

  bool is_goal(const State& s) {
    const SafeInterval& in = intervals(vertex(s))[s.interval];
    if (s.phase == park)
      return std::isinf(in.hi) && may_stay(s.node) &&
             (req_.keep_off_robot < 0 ||
              reservations_.clear_of(req_.view.robot, pose(s.node), req_.keep_off_robot, req_.keep_off));
    if (last_carry(s) && !req_.park) return in.hi >= std::max(s.g + req_.hold, req_.hold_until);
    return false;
  }

  static std::uint64_t key_of(Phase phase, std::uint32_t node, std::uint32_t interval) {
    return ((static_cast<std::uint64_t>(node) << 24 | interval) << 2) | phase;
  }

  void push(Phase phase, std::uint32_t node, std::uint32_t interval, double g, int parent, double depart, bool moved,
            const graph::Edge* via = nullptr) {
    // An approach that cannot enter by latest_entry leads nowhere: a search
    // that must fail (a receiver too far to come in time) stops early.
    if (phase == approach && !req_.carry.empty() && g + straight_to_carry(node) > req_.latest_entry) return;
    if (phase == approach && approach_over_) return;
    auto [it, inserted] = index_.emplace(key_of(phase, node, interval), static_cast<int>(states_.size()));
    if (inserted) {
      states_.push_back({phase, node, interval, g, parent, depart, moved, false});
    } else {
      State& old = states_[it->second];
      if (old.closed || old.g <= g) return;
      old.g = g;
      old.parent = parent;
      old.depart = depart;
      old.moved = moved;
    }
    State& s = states_[it->second];
    if (phase == carry && node == 0 && parent >= 0 && states_[parent].phase == approach) note_taken_over(interval, g);
    s.on_roadmap = via != nullptr;
    if (via) s.via = *via;
    const Estimate e = estimate(s);
    // Past the end of carry (parking) its arrival is already known.
    const bool arrived = phase == park && !req_.carry.empty();
    if (!arrived && e.f > req_.arrive_by + 1e-9) return;
    open_.push({e.f, e.ahead, order_++, it->second});
  }

  // Every safe arrival at `target` by the motion from state `id`, none before `not_before`.
  void move(int id, Phase phase, std::uint32_t node, graph::VertexId target, double duration,
            const graph::Edge* via = nullptr, double not_before = 0.0) {
    const State s = states_[id];
    const SafeInterval from = intervals(vertex(s))[s.interval];
    const auto& to = intervals(target);
    for (std::size_t j = 0; j < to.size(); ++j) {
      if (to[j].lo > from.hi + duration) break;
      if (to[j].hi < s.g + duration) continue;
      const double lo = std::max({s.g, to[j].lo - duration, not_before - duration});
      const double hi = std::min(from.hi, to[j].hi - duration);
      // A state already closed, or reached as early as this motion could, gains nothing from it.
      if (const auto known = index_.find(key_of(phase, node, static_cast<std::uint32_t>(j))); known != index_.end())
        if (const State& old = states_[known->second]; old.closed || old.g <= lo + duration) continue;
      const auto tau = req_.type->holonomic() ? reservations_.earliest_departure(req_.view, pose(vertex(s)),
                                                                                 pose(target), duration, lo, hi)
                                              : departure_along(vertex(s), target, duration, lo, hi);
      if (tau) push(phase, node, static_cast<std::uint32_t>(j), *tau + duration, id, *tau, true, via);
    }
  }

  void expand(int id) {
    const State s = states_[id];
    const SafeInterval in = intervals(vertex(s))[s.interval];
    if (s.phase == approach && s.node == req_.carry.front() && s.g <= req_.latest_entry) {
      const double done = std::max(s.g, req_.ready) + req_.dwell;
      if (done <= in.hi) push(carry, 0, s.interval, done, id, s.g, false);
    }
    if (last_carry(s) && req_.park) push(park, req_.carry.back(), s.interval, s.g, id, s.g, false);
    if (s.phase == carry && s.node + 1 < req_.carry.size()) {
      const graph::VertexId u = req_.carry[s.node + 1];
      move(id, carry, s.node + 1, u, geometry::motion_duration(*req_.type, pose(req_.carry[s.node]), pose(u)));
    }
    if (s.phase == carry || s.phase == detour) {
      if (!req_.carry_distances || last_carry(s)) return;
      // Off the path and round whoever is on it, back onto it where the roadmap meets it.
      for (const auto [u, e, weight] : roadmap_.out_edges(vertex(s))) {
        if (!roadmap_.usable(e, true) || !std::isfinite(to_end(u))) continue;
        if (const auto on = on_path_.find(u); on != on_path_.end())
          move(id, carry, on->second, u, weight, &e);
        else
          move(id, detour, u, u, weight, &e);
      }
      return;
    }
    // Unchecked edges count as valid here; the caller checks the edges of
    // the leg found and searches again without those found invalid (Lazy PRM).
    for (const auto [u, e, weight] : roadmap_.out_edges(s.node)) {
      if (!roadmap_.usable(e, true)) continue;  // usable motion edges only
      // A receiver comes to the hand-off pose when the payload is there, not
      // before: it waits elsewhere, leaving the shared place to others.
      const bool to_handoff = s.phase == approach && u == req_.carry.front();
      move(id, s.phase, u, u, weight, &e, to_handoff ? req_.ready : 0.0);
    }
  }

  LegResult& finish(int goal, LegResult& result) {
    std::vector<int> chain;
    for (int id = goal; id >= 0; id = states_[id].parent) chain.push_back(id);
    std::reverse(chain.begin(), chain.end());
    Trajectory t(req_.start_time, pose(req_.start));
    for (std::size_t i = 1; i < chain.size(); ++i) {
      const State& s = states_[chain[i]];
      const State& p = states_[chain[i - 1]];
      const geometry::Pose2& at = pose(vertex(s));
      if (s.moved) t.append(s.depart, pose(vertex(p)));
      if (s.moved && !req_.type->holonomic()) {
        // Every step of the curve (its departure was checked along them).
        const auto steps = geometry::motion_samples(*req_.type, pose(vertex(p)), pose(vertex(s)), req_.resolution);
        for (std::size_t k = 1; k + 1 < steps.size(); ++k) t.append(s.depart + steps[k].t, steps[k].pose);
      }
      t.append(s.g, at);
      if (p.phase == approach && s.phase == carry) {
        result.entry = p.g;
        result.handoff = std::max(p.g, req_.ready);
      }
    }
    for (const int id : chain) {
      const State& s = states_[id];
      const bool carrying = s.phase == carry || s.phase == detour;
      if (carrying && (result.carried.empty() || result.carried.back() != vertex(s)))
        result.carried.push_back(vertex(s));
      if (last_carry(s)) {
        result.exit = s.g;
        result.exit_hold_limit = intervals(vertex(s))[s.interval].hi;
      }
    }
    for (const int id : chain)
      if (states_[id].on_roadmap) edges_.push_back(states_[id].via);
    result.found = true;
    result.end = vertex(states_[goal]);
    result.trajectory = std::move(t);
    return result;
  }

  const graph::Roadmap& roadmap_;
  const Reservations& reservations_;
  const LegRequest& req_;
  const core::StopCondition& stop_;
  std::vector<double> rest_;  // carry time still ahead at each carry index (at most, with detours)
  std::unordered_map<graph::VertexId, std::uint32_t> on_path_;  // carry vertex -> its (last) index
  std::unordered_map<graph::VertexId, std::vector<SafeInterval>> cache_;
  CurveCache own_curves_;
  CurveCache* curves_;
  std::unordered_map<std::uint64_t, int> index_;
  std::vector<State> states_;
  // Its own best-first loop, not graph's: states are (vertex, safe interval,
  // phase), made as the search reaches them, with costs in arrival time, so
  // the vertex-indexed workspace and open list of graph/LazySearch do not fit.
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open_;
  long order_ = 0;
  std::vector<graph::Edge> edges_;
  std::vector<double> soonest_taken_;  // per safe interval at the hand-off pose; -inf once reached (or never)
  int entries_to_reach_ = 0;
  bool approach_over_ = false;
};

}  // namespace

const std::vector<Reservations::QueryStep>& CurveCache::checked(const Reservations& reservations, int robot,
                                                                const geometry::AgentType& type,
                                                                const geometry::Pose2& from, const geometry::Pose2& to,
                                                                graph::VertexId a, graph::VertexId b,
                                                                double resolution) {
  auto& of_type = curves_[&type];
  const std::uint64_t key = static_cast<std::uint64_t>(a) << 32 | b;
  if (const auto it = of_type.find(key); it != of_type.end()) return it->second;
  if (size_ >= kMaxCurves) {
    for (auto& [t, curves] : curves_) curves.clear();
    size_ = 0;
  }
  ++size_;
  return of_type.emplace(key, reservations.query_steps(robot, geometry::motion_samples(type, from, to, resolution)))
      .first->second;
}

LegResult plan_leg(graph::Roadmap& roadmap, const Reservations& reservations, const LegRequest& request,
                   graph::EdgeValidator& validator, const core::StopCondition& stop) {
  long expansions = 0;
  for (;;) {
    LegSearch search(roadmap, reservations, request, stop);
    LegResult result = search.run();
    expansions += result.expansions;
    result.expansions = expansions;
    if (!result.found && request.park && request.handoff_places) {
      // Nowhere clear of the hand-off places: anywhere it may stay, then.
      LegRequest anywhere = request;
      anywhere.handoff_places = nullptr;
      LegResult fallback = plan_leg(roadmap, reservations, anywhere, validator, stop);
      fallback.expansions += expansions;
      return fallback;
    }
    if (!result.found) return result;
    // Check every edge, not only up to the first invalid one: the verdicts serve the next search.
    bool valid = true;
    for (const auto& e : search.edges()) valid = validator.validate(roadmap, e) && valid;
    if (valid) return result;
  }
}

}  // namespace itplan::schedule
