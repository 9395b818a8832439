#include <itplan/graph/Lattice.hpp>

#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <unordered_map>

namespace itplan::graph {
namespace {

using core::kInf;
constexpr std::uint64_t kOrigin = std::numeric_limits<std::uint64_t>::max() - 1;
constexpr std::uint64_t kGoal = std::numeric_limits<std::uint64_t>::max();
// Ends a search measures its bound against one by one; more get none (Dijkstra).
constexpr std::size_t kMaxBoundEnds = 256;

geometry::Pose2 heading_pose(double x, double y, int k, int headings) {
  return {x, y, geometry::wrap_angle(2.0 * std::numbers::pi * k / headings)};
}

struct Candidate {
  int di, dj, to;
  double duration;
};

// Every lattice pose within reach of (0, 0, heading k) by the type's curve,
// by duration, as a dense table and as a list sorted by duration.
struct Reachable {
  int m = 0, headings = 0;
  std::vector<std::vector<double>> table;  // per start heading: duration by cell, kInf beyond reach
  std::vector<std::vector<Candidate>> sorted;

  std::size_t cell(int di, int dj, int to) const {
    const int side = 2 * m + 1;
    return (static_cast<std::size_t>(di + m) * side + static_cast<std::size_t>(dj + m)) * headings +
           static_cast<std::size_t>(to);
  }
  double duration(int from, int di, int dj, int to) const {
    if (std::abs(di) > m || std::abs(dj) > m) return kInf;
    return table[static_cast<std::size_t>(from)][cell(di, dj, to)];
  }
};

Reachable reachable(const geometry::AgentType& type, double spacing, int headings, double reach) {
  Reachable r;
  r.m = static_cast<int>(std::ceil(reach / spacing));
  r.headings = headings;
  const int side = 2 * r.m + 1;
  for (int k = 0; k < headings; ++k) {
    const geometry::Pose2 from = heading_pose(0.0, 0.0, k, headings);
    std::vector<double> table(static_cast<std::size_t>(side) * side * headings, kInf);
    std::vector<Candidate> list;
    for (int di = -r.m; di <= r.m; ++di)
      for (int dj = -r.m; dj <= r.m; ++dj)
        for (int to = 0; to < headings; ++to) {
          if (di == 0 && dj == 0 && to == k) continue;
          const geometry::Pose2 end = heading_pose(di * spacing, dj * spacing, to, headings);
          if (geometry::motion_curve(type, from, end).length() > reach) continue;
          const double d = geometry::motion_duration(type, from, end);
          table[r.cell(di, dj, to)] = d;
          list.push_back({di, dj, to, d});
        }
    std::sort(list.begin(), list.end(), [](const Candidate& a, const Candidate& b) {
      return std::tie(a.duration, a.di, a.dj, a.to) < std::tie(b.duration, b.di, b.dj, b.to);
    });
    r.table.push_back(std::move(table));
    r.sorted.push_back(std::move(list));
  }
  return r;
}

// A candidate is kept unless another lattice pose splits it into two
// reachable legs that together take no longer: the lattice then still holds
// every quickest way of the full set, with far fewer primitives to expand.
bool splits(const Reachable& r, int from, const Candidate& c) {
  for (const Candidate& s : r.sorted[static_cast<std::size_t>(from)]) {
    if (s.duration >= c.duration) return false;
    if (s.di == c.di && s.dj == c.dj && s.to == c.to) continue;
    const double rest = r.duration(s.to, c.di - s.di, c.dj - s.dj, c.to);
    if (s.duration + rest <= c.duration * (1.0 + 1e-9)) return true;
  }
  return false;
}

}  // namespace

Lattice::Lattice(const geometry::FreeSpace& space, double resolution, LatticeSettings settings)
    : space_(space), resolution_(resolution), settings_(settings) {
  const geometry::AgentType& type = space_.agent_type();
  if (type.holonomic()) throw UsageError("Lattice: for a type with a turning radius");
  const double radius = type.kinematics.turning_radius;
  if (settings_.spacing <= 0.0) settings_.spacing = radius / 2.0;
  // A car that reverses reaches many poses near it by short curves with
  // cusps: at 1.5 radii it has a third of the primitives it has at 2, and
  // its ways take 0.3% longer (180 m of open water, radius 4 m).
  if (settings_.reach <= 0.0) settings_.reach = (type.reversible() ? 1.5 : 2.0) * radius;
  if (settings_.headings < 4) throw UsageError("Lattice: at least 4 headings");
  const int headings = settings_.headings;
  const Reachable r = reachable(type, settings_.spacing, headings, settings_.reach);
  out_.assign(static_cast<std::size_t>(headings), {});
  in_.assign(static_cast<std::size_t>(headings), {});
  for (int k = 0; k < headings; ++k)
    for (const Candidate& c : r.sorted[static_cast<std::size_t>(k)]) {
      if (splits(r, k, c)) continue;
      out_[static_cast<std::size_t>(k)].push_back({c.di, c.dj, c.to, c.duration});
      in_[static_cast<std::size_t>(c.to)].push_back({c.di, c.dj, k, c.duration});
    }
}

std::size_t Lattice::num_primitives() const {
  std::size_t n = 0;
  for (const auto& p : out_) n += p.size();
  return n;
}

LatticeWay Lattice::way_from(const geometry::Pose2& from, std::span<const geometry::Pose2> to,
                             const core::StopCondition& stop) const {
  return search(from, to, true, stop);
}

LatticeWay Lattice::way_to(std::span<const geometry::Pose2> from, const geometry::Pose2& to,
                           const core::StopCondition& stop) const {
  return search(to, from, false, stop);
}

// One A* over lattice states from `origin`, forward (the type drives away
// from it) or backward (towards it), until a leg to one of `ends` is the
// quickest thing left. The bound, straight-line distance to the nearest end
// over the top speed, is consistent: no motion is quicker.
struct Lattice::Search {
  const Lattice& lattice;
  const geometry::Pose2& origin;
  std::span<const geometry::Pose2> ends;
  bool forward;

  Search(const Lattice& l, const geometry::Pose2& o, std::span<const geometry::Pose2> e, bool f)
      : lattice(l), origin(o), ends(e), forward(f) {}

  struct Node {
    double g = kInf;
    std::uint64_t parent = kOrigin;
    bool closed = false;
    bool valid = true;
  };
  std::unordered_map<std::uint64_t, Node> nodes;
  using Entry = std::pair<double, std::uint64_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> end_cells;
  double goal_g = kInf;
  std::uint64_t goal_parent = kOrigin;
  std::size_t goal_end = 0;
  long nx = 0, ny = 0;

  const geometry::AgentType& type() const { return lattice.space_.agent_type(); }
  double spacing() const { return lattice.settings_.spacing; }
  int headings() const { return lattice.settings_.headings; }

  std::uint64_t key(long i, long j, int k) const {
    return (static_cast<std::uint64_t>(i) * static_cast<std::uint64_t>(ny + 1) + static_cast<std::uint64_t>(j)) *
               static_cast<std::uint64_t>(headings()) +
           static_cast<std::uint64_t>(k);
  }
  void unkey(std::uint64_t key, long& i, long& j, int& k) const {
    k = static_cast<int>(key % static_cast<std::uint64_t>(headings()));
    const std::uint64_t cell = key / static_cast<std::uint64_t>(headings());
    i = static_cast<long>(cell / static_cast<std::uint64_t>(ny + 1));
    j = static_cast<long>(cell % static_cast<std::uint64_t>(ny + 1));
  }
  geometry::Pose2 pose(std::uint64_t key) const {
    if (key == kOrigin) return origin;
    long i, j;
    int k;
    unkey(key, i, j, k);
    const geometry::Bounds& b = lattice.space_.world().bounds;
    return heading_pose(b.xmin + static_cast<double>(i) * spacing(), b.ymin + static_cast<double>(j) * spacing(), k,
                        headings());
  }
  std::uint64_t end_cell(double x, double y) const {
    const double c = lattice.settings_.reach;
    const auto cx = static_cast<std::int64_t>(std::floor(x / c)), cy = static_cast<std::int64_t>(std::floor(y / c));
    return static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(cy);
  }

  double bound(const geometry::Pose2& p) const {
    if (ends.size() > kMaxBoundEnds) return 0.0;
    double d = kInf;
    for (const auto& e : ends) d = std::min(d, std::hypot(p.x - e.x, p.y - e.y));
    return d / type().speed;
  }
  // The motion between a and b in driving order, its duration if it is
  // valid and within reach.
  std::optional<double> leg(const geometry::Pose2& a, const geometry::Pose2& b) const {
    const geometry::Pose2& from = forward ? a : b;
    const geometry::Pose2& to = forward ? b : a;
    if (std::hypot(a.x - b.x, a.y - b.y) > lattice.settings_.reach) return std::nullopt;
    if (geometry::motion_curve(type(), from, to).length() > lattice.settings_.reach) return std::nullopt;
    if (!lattice.space_.is_motion_valid(from, to, lattice.resolution_)) return std::nullopt;
    return geometry::motion_duration(type(), from, to);
  }
  void relax(std::uint64_t from, double g, std::uint64_t to, double duration) {
    Node& n = nodes[to];
    if (n.closed || g + duration >= n.g) return;
    n.g = g + duration;
    n.parent = from;
    open.emplace(n.g + bound(pose(to)), to);
  }
  void reach_ends(std::uint64_t from, double g) {
    const geometry::Pose2 p = pose(from);
    const double c = lattice.settings_.reach;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = end_cells.find(end_cell(p.x + dx * c, p.y + dy * c));
        if (it == end_cells.end()) continue;
        for (const std::size_t e : it->second) {
          const auto d = leg(p, ends[e]);
          if (d && g + *d < goal_g) goal_g = g + *d, goal_parent = from, goal_end = e;
        }
      }
  }
  // Whether the lattice state is a pose the type may take; the first
  // verdict is kept.
  bool valid(std::uint64_t key) {
    auto [it, added] = nodes.try_emplace(key);
    if (added) it->second.valid = lattice.space_.is_valid(pose(key));
    return it->second.valid;
  }

  LatticeWay run(const core::StopCondition& stop) {
    LatticeWay way;
    const geometry::Bounds& b = lattice.space_.world().bounds;
    nx = static_cast<long>(std::floor(b.width() / spacing()));
    ny = static_cast<long>(std::floor(b.height() / spacing()));
    if (ends.empty()) return way;
    for (std::size_t e = 0; e < ends.size(); ++e) end_cells[end_cell(ends[e].x, ends[e].y)].push_back(e);
    reach_ends(kOrigin, 0.0);
    // Onto the lattice: every state within reach of the origin.
    const double r = lattice.settings_.reach;
    const long i0 = std::max(0L, static_cast<long>(std::floor((origin.x - r - b.xmin) / spacing())));
    const long i1 = std::min(nx, static_cast<long>(std::ceil((origin.x + r - b.xmin) / spacing())));
    const long j0 = std::max(0L, static_cast<long>(std::floor((origin.y - r - b.ymin) / spacing())));
    const long j1 = std::min(ny, static_cast<long>(std::ceil((origin.y + r - b.ymin) / spacing())));
    for (long i = i0; i <= i1; ++i)
      for (long j = j0; j <= j1; ++j)
        for (int k = 0; k < headings(); ++k) {
          const std::uint64_t s = key(i, j, k);
          if (!valid(s)) continue;
          if (const auto d = leg(origin, pose(s))) relax(kOrigin, 0.0, s, *d);
        }
    const auto& primitives = forward ? lattice.out_ : lattice.in_;
    const int sign = forward ? 1 : -1;
    while (!open.empty()) {
      const auto [f, s] = open.top();
      open.pop();
      if (f >= goal_g) break;  // nothing left is quicker than the way found
      Node& n = nodes[s];
      if (n.closed) continue;
      n.closed = true;
      if (++way.states % 64 == 0) stop.check();
      if (way.states > lattice.settings_.max_states) {
        way.outcome = LatticeOutcome::exhausted;
        return way;
      }
      const double g = n.g;
      reach_ends(s, g);
      long i, j;
      int k;
      unkey(s, i, j, k);
      const geometry::Pose2 p = pose(s);
      for (const LatticePrimitive& m : primitives[static_cast<std::size_t>(k)]) {
        const long ni = i + sign * m.di, nj = j + sign * m.dj;
        if (ni < 0 || nj < 0 || ni > nx || nj > ny) continue;
        const std::uint64_t t = key(ni, nj, m.to);
        if (!valid(t)) continue;
        const Node& seen = nodes[t];
        if (seen.closed || g + m.duration >= seen.g) continue;
        const geometry::Pose2 q = pose(t);
        const bool free = lattice.space_.is_motion_valid(forward ? p : q, forward ? q : p, lattice.resolution_);
        if (free) relax(s, g, t, m.duration);
      }
    }
    if (goal_g == kInf) return way;  // none: every reachable state expanded
    way.outcome = LatticeOutcome::found;
    way.end = goal_end;
    way.poses.push_back(ends[goal_end]);
    for (std::uint64_t s = goal_parent; s != kOrigin; s = nodes[s].parent) way.poses.push_back(pose(s));
    way.poses.push_back(origin);
    if (forward) std::reverse(way.poses.begin(), way.poses.end());
    return way;
  }
};

LatticeWay Lattice::search(const geometry::Pose2& origin, std::span<const geometry::Pose2> ends, bool forward,
                           const core::StopCondition& stop) const {
  Search s(*this, origin, ends, forward);
  return s.run(stop);
}

}  // namespace itplan::graph
