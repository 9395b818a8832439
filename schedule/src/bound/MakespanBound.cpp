#include <itplan/schedule/MakespanBound.hpp>

#include <itplan/core/Numbers.hpp>
#include "FreeDistance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <unordered_map>
#include <variant>

namespace itplan::schedule {
namespace {

using core::kInf;
// Metres within which a point counts as on a free region's boundary.
constexpr double kOnBoundary = 1e-6;
constexpr int kAnyRegion = -1;

geometry::Point2 point_of(const geometry::Pose2& p) { return {p.x, p.y}; }

// Whether the footprint holds the pose's origin: then a valid pose's origin
// lies in the free regions, and a robot's origin stays in one of them.
bool holds_origin(const geometry::Footprint& footprint) {
  const auto* polygon = std::get_if<geometry::PolygonFootprint>(&footprint);
  if (!polygon) return true;
  const auto& pts = polygon->points;
  int sign = 0;
  for (std::size_t i = 0, n = pts.size(), j = n - 1; i < n; j = i++) {
    const double cross = pts[j].x() * pts[i].y() - pts[j].y() * pts[i].x();
    const int s = cross > 1e-12 ? 1 : cross < -1e-12 ? -1 : 0;
    if (s != 0 && sign != 0 && s != sign) return false;
    if (s != 0) sign = s;
  }
  return true;
}

// The free region of `space` the point lies in; kAnyRegion when it cannot
// say for sure (on a boundary two regions share, or the type's origin may
// leave its free regions), which only makes the bound weaker.
int region_of(const geometry::FreeSpace& space, bool regions_hold_origin, const geometry::Point2& p) {
  if (!regions_hold_origin) return kAnyRegion;
  int found = kAnyRegion, candidates = 0;
  const auto& regions = space.regions();
  for (std::size_t k = 0; k < regions.size(); ++k)
    if (distance_to_region(regions[k], p) <= kOnBoundary) {
      found = static_cast<int>(k);
      ++candidates;
    }
  return candidates == 1 ? found : kAnyRegion;
}

bool same_part(int a, int b) { return a == kAnyRegion || b == kAnyRegion || a == b; }

// An interaction pose of a placed template.
struct Site {
  geometry::Point2 at;
  int type = -1;
  int region = kAnyRegion;
  double receiver = kInf;  // the earliest any robot of its type could stand there
  RegionDistances::From from;
};

struct Exchange {
  int to = -1;        // site
  double cost = 0.0;  // W
};

struct Robot {
  geometry::Point2 at;
  int type = -1;
  int region = kAnyRegion;
  RegionDistances::From from;
};

// The flows' graph: per site, the payload arrived (a) or received (r);
// the search is over these 2n nodes and a goal.
class Flows {
 public:
  Flows(const graph::Roadmap& roadmap, const std::vector<geometry::AgentType>& types,
        const std::vector<geometry::FreeSpace>& spaces, const BoundFleet& fleet)
      : types_(types), spaces_(spaces), ways_(types.size()) {
    for (std::size_t t = 0; t < types.size(); ++t) {
      hold_.push_back(holds_origin(types[t].footprint) ? 1 : 0);
      ways_[t].resize(spaces[t].regions().size());
    }
    for (std::size_t r = 0; r < fleet.type.size(); ++r) {
      Robot robot;
      robot.at = point_of(fleet.start[r]);
      robot.type = fleet.type[r];
      robot.region = region_of(spaces[robot.type], hold_[robot.type], robot.at);
      robot.from = from(robot.type, robot.region, robot.at);
      robots_.push_back(std::move(robot));
    }
    std::vector<int> site_of(roadmap.num_vertices(), -1);
    for (graph::VertexId v = 0; v < roadmap.num_vertices(); ++v) {
      const auto& data = roadmap.vertex(v);
      if (data.role != graph::VertexRole::interaction || data.layer < 0) continue;
      Site s;
      s.at = point_of(data.pose);
      s.type = data.layer;
      s.region = region_of(spaces[s.type], hold_[s.type], s.at);
      s.from = from(s.type, s.region, s.at);
      // The nearest robot: ways are no shorter than straight lines, so nearest first.
      for (const auto& [straight, r] : nearest_first(s.at, s.type)) {
        if (straight / types[s.type].speed >= s.receiver) break;
        if (same_part(robots_[r].region, s.region))
          s.receiver = std::min(s.receiver, way(s.type, s.region, robots_[r].from, s.from) / types[s.type].speed);
      }
      site_of[v] = static_cast<int>(sites_.size());
      sites_.push_back(std::move(s));
    }
    out_.resize(sites_.size());
    for (const graph::Edge e : roadmap.edges()) {
      const auto& d = roadmap.edge(e);
      if (d.kind != graph::EdgeKind::interaction) continue;
      const int a = site_of[roadmap.source(e)], b = site_of[roadmap.target(e)];
      if (a >= 0 && b >= 0) out_[a].push_back({b, d.weight});
    }
    // Sites a carrier can go between: same type, same part of its free space,
    // with the straight line's time; the way's is found when a search needs it.
    peers_.resize(sites_.size());
    for (std::size_t i = 0; i < sites_.size(); ++i)
      for (std::size_t j = 0; j < sites_.size(); ++j) {
        const Site &a = sites_[i], &b = sites_[j];
        if (a.type != b.type || !same_part(a.region, b.region)) continue;
        peers_[i].push_back({static_cast<int>(j), (a.at - b.at).norm() / types[a.type].speed});
      }
  }

  // Seconds carrying from site i to its peer j: the way in their part of the free space.
  double carrying(int i, int j) const {
    const auto key = static_cast<std::uint64_t>(i) << 32 | static_cast<std::uint32_t>(j);
    if (const auto it = carrying_.find(key); it != carrying_.end()) return it->second;
    const Site &a = sites_[i], &b = sites_[j];
    const int region = a.region == kAnyRegion ? b.region : a.region;
    return carrying_[key] = way(a.type, region, a.from, b.from) / types_[a.type].speed;
  }

  // The robots of a type by straight-line distance from p, nearest first: (metres, robot).
  std::vector<std::pair<double, int>> nearest_first(const geometry::Point2& p, int type) const {
    std::vector<std::pair<double, int>> out;
    for (std::size_t r = 0; r < robots_.size(); ++r)
      if (type < 0 || robots_[r].type == type) out.emplace_back((robots_[r].at - p).norm(), static_cast<int>(r));
    std::sort(out.begin(), out.end());
    return out;
  }

  // A task's start or goal as seen from each part of each type's free space.
  class Ends {
   public:
    struct Part {
      bool reaches = false;  // a pose of the part lies within the radius
      bool clear = false;    // the whole disc of the radius lies in the part: ways from its centre count
      RegionDistances::From from;
      double pickup = kInf;  // the nearest robot's drive to within the radius
    };
    const Part& part(int type, int region) const { return parts_[type][region + 1]; }
    bool reaches(int type, int region) const { return part(type, region).reaches; }
    bool clear(int type, int region) const { return part(type, region).clear; }
    const RegionDistances::From& from(int type, int region) const { return part(type, region).from; }
    double pickup(int type, int region) const { return part(type, region).pickup; }
    // Seconds from the disc to the site (or back) for the site's type.
    double seconds_to(const Flows& flows, const Site& s, double rho) const {
      const double metres = clear(s.type, s.region) ? flows.way(s.type, s.region, from(s.type, s.region), s.from)
                                                    : (s.from.at - at_).norm();
      return (metres - rho) / flows.types_[s.type].speed;
    }

    geometry::Point2 at_;
    std::vector<std::vector<Part>> parts_;  // per type: any region, then each region
  };

  Ends ends(const geometry::Point2& p, double rho) const {
    Ends e;
    e.at_ = p;
    e.parts_.resize(types_.size());
    for (std::size_t t = 0; t < types_.size(); ++t) {
      const auto& regions = spaces_[t].regions();
      auto& parts = e.parts_[t];
      parts.resize(regions.size() + 1);
      for (std::size_t k = 0; k < regions.size(); ++k) {
        Ends::Part& part = parts[k + 1];
        const double d = distance_to_region(regions[k], p);
        part.reaches = !hold_[t] || d <= rho + kOnBoundary;
        part.clear = hold_[t] && d == 0.0 && distance_to_boundary(regions[k], p) >= rho;
        if (part.clear) part.from = from(static_cast<int>(t), static_cast<int>(k), p);
        parts[0].reaches = parts[0].reaches || part.reaches;
      }
      if (!hold_[t]) parts[0].reaches = true;
    }
    // Nearest robots first: once a robot's straight line is no sooner than a
    // part's pickup, no robot farther out can make that pickup sooner.
    for (const auto& [straight, index] : nearest_first(p, -1)) {
      const Robot& r = robots_[index];
      auto& parts = e.parts_[r.type];
      const double soonest = std::max(0.0, straight - rho) / types_[r.type].speed;
      for (std::size_t k = 0; k < parts.size(); ++k) {
        const int region = static_cast<int>(k) - 1;
        if (!parts[k].reaches || !same_part(r.region, region) || soonest >= parts[k].pickup) continue;
        const bool geodesic = region != kAnyRegion && parts[k].clear;
        const double metres = geodesic ? way(r.type, region, r.from, parts[k].from) : straight;
        parts[k].pickup = std::min(parts[k].pickup, std::max(0.0, metres - rho) / types_[r.type].speed);
      }
    }
    return e;
  }

  // The earliest dropoff, or (workload_type >= 0) the least time robots of
  // that type spend carrying and handing over, of any flow of the task.
  // `start` and `goal`: ends() of the task's start and goal.
  double search(const scenario::Task& task, const Ends& start, const Ends& goal, int workload_type) const {
    const bool timed = workload_type < 0;
    const double rho = task.radius;
    const auto counted = [&](int type, double seconds) {
      return timed || type == workload_type ? std::max(0.0, seconds) : 0.0;
    };
    // Pickup: the nearest robot of the type in the part of its free space
    // the carrier goes on in, and not before the payload is released.
    const auto pickup = [&](int type, int region) {
      const double p = start.pickup(type, region);
      return timed ? std::max(p, task.release) : (p < kInf ? 0.0 : kInf);
    };
    const std::size_t n = sites_.size();
    std::vector<double> label(2 * n + 1, kInf);  // arrived: i, received: n + i, dropped off: 2n
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    const auto relax = [&](int node, double value) {
      if (value < label[node]) {
        label[node] = value;
        open.push({value, node});
      }
    };
    // Straight to the goal by one robot, which stays in its part of the free space.
    for (const Robot& r : robots_) {
      if (!start.reaches(r.type, r.region) || !goal.reaches(r.type, r.region)) continue;
      const double metres = start.clear(r.type, r.region) && goal.clear(r.type, r.region)
                                ? way(r.type, r.region, start.from(r.type, r.region), goal.from(r.type, r.region))
                                : (task.start - task.goal).norm();
      relax(static_cast<int>(2 * n),
            pickup(r.type, r.region) + counted(r.type, (metres - 2 * rho) / types_[r.type].speed));
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Site& s = sites_[i];
      const double p = pickup(s.type, s.region);
      if (p < kInf) relax(static_cast<int>(i), p + counted(s.type, start.seconds_to(*this, s, rho)));
    }
    while (!open.empty()) {
      const auto [value, node] = open.top();
      open.pop();
      if (value > label[node]) continue;
      if (node == static_cast<int>(2 * n)) return value;
      if (node < static_cast<int>(n)) {
        const Site& giver = sites_[node];
        for (const Exchange& x : out_[node]) {
          const Site& receiver = sites_[x.to];
          if (receiver.receiver == kInf) continue;
          const double handing = (timed || giver.type == workload_type ? x.cost : 0.0) +
                                 (!timed && receiver.type == workload_type ? x.cost : 0.0);
          relax(static_cast<int>(n) + x.to, (timed ? std::max(value, receiver.receiver) : value) + handing);
        }
        continue;
      }
      const int i = node - static_cast<int>(n);
      const Site& held = sites_[i];
      if (goal.reaches(held.type, held.region))
        relax(static_cast<int>(2 * n), value + counted(held.type, goal.seconds_to(*this, held, rho)));
      // A carry's way is no shorter than its straight line: found only where that could improve.
      const bool carrying_counts = timed || held.type == workload_type;
      for (const auto& [j, straight] : peers_[i])
        if (!carrying_counts)
          relax(j, value);
        else if (value + std::max(0.0, straight) < label[j])
          relax(j, value + std::max(0.0, carrying(i, j)));
    }
    return kInf;
  }

 private:
  // The ways inside region k of type t's free space (built when first asked for).
  const RegionDistances* ways_in(int type, int region) const {
    if (region == kAnyRegion || !hold_[type]) return nullptr;
    auto& w = ways_[type][region];
    if (!w) w = std::make_unique<RegionDistances>(spaces_[type].regions()[region]);
    return w.get();
  }
  RegionDistances::From from(int type, int region, const geometry::Point2& p) const {
    const RegionDistances* w = ways_in(type, region);
    return w ? w->from(p) : RegionDistances::From{p, false, {}};
  }
  // The shortest way between two points of one part of a type's free space (straight when it cannot say).
  double way(int type, int region, const RegionDistances::From& a, const RegionDistances::From& b) const {
    const RegionDistances* w = ways_in(type, region);
    return w ? w->distance(a, b) : (a.at - b.at).norm();
  }

  const std::vector<geometry::AgentType>& types_;
  const std::vector<geometry::FreeSpace>& spaces_;
  std::vector<char> hold_;  // per type: its free regions hold its robots' origins
  mutable std::vector<std::vector<std::unique_ptr<RegionDistances>>> ways_;
  std::vector<Robot> robots_;
  std::vector<Site> sites_;
  std::vector<std::vector<Exchange>> out_;
  std::vector<std::vector<std::pair<int, double>>> peers_;      // (site, straight-line seconds)
  mutable std::unordered_map<std::uint64_t, double> carrying_;  // (i, j) -> seconds, as found
};

}  // namespace

MakespanBound makespan_lower_bound(const graph::Roadmap& roadmap, const std::vector<geometry::AgentType>& types,
                                   const std::vector<geometry::FreeSpace>& spaces, const BoundFleet& fleet,
                                   const std::vector<scenario::Task>& tasks) {
  const Flows flows(roadmap, types, spaces, fleet);
  MakespanBound bound;
  std::vector<std::pair<Flows::Ends, Flows::Ends>> ends;  // each task's, for every search of it
  for (const auto& task : tasks) {
    ends.emplace_back(flows.ends(task.start, task.radius), flows.ends(task.goal, task.radius));
    const double t = flows.search(task, ends.back().first, ends.back().second, -1);
    bound.task_delivery.push_back(t);
    if (t < kInf) bound.delivery = std::max(bound.delivery, t);
  }
  for (std::size_t type = 0; type < types.size(); ++type) {
    const long robots = std::count(fleet.type.begin(), fleet.type.end(), static_cast<int>(type));
    if (robots == 0) continue;
    double work = 0.0;
    for (std::size_t k = 0; k < tasks.size(); ++k)
      if (bound.task_delivery[k] < kInf)
        work += flows.search(tasks[k], ends[k].first, ends[k].second, static_cast<int>(type));
    bound.workload = std::max(bound.workload, work / static_cast<double>(robots));
  }
  bound.value = std::max(bound.delivery, bound.workload);
  return bound;
}

}  // namespace itplan::schedule
