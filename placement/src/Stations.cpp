#include <itplan/placement/Stations.hpp>

#include <itplan/graph/Roadmap.hpp>

#include <algorithm>
#include <cmath>
#include <deque>

namespace itplan::placement {
namespace {
constexpr double kCornerTurn = 0.15;  // radians (about 9 degrees): a corner worth a station of its own
// At a corner the frame faces along the bisector; where the template does not
// fit there (a tip too narrow for the boat at the very point), it slides
// along its own axis, into the second kind first, this far in steps.
constexpr double kSlideStep = 0.25, kMaxSlide = 3.0;

geometry::Pose2 slid(const geometry::Pose2& frame, double dx) { return geometry::compose(frame, {dx, 0.0, 0.0}); }
}  // namespace

TemplateWays template_ways(const templates::BuiltTemplate& built) {
  TemplateWays out;
  for (const auto& p : built.participants) {
    // Breadth first from the start: the fewest edges to the interaction pose.
    std::vector<std::vector<std::uint32_t>> next(p.poses.size());
    for (const auto& [a, b] : p.edges) next[a].push_back(b), next[b].push_back(a);
    std::vector<std::uint32_t> parent(p.poses.size(), graph::kNone);
    std::deque<std::uint32_t> queue{p.start};
    parent[p.start] = p.start;
    while (!queue.empty()) {
      const auto v = queue.front();
      queue.pop_front();
      for (const auto w : next[v])
        if (parent[w] == graph::kNone) parent[w] = v, queue.push_back(w);
    }
    std::vector<geometry::Pose2> way;
    if (parent[p.goal] != graph::kNone)
      for (std::uint32_t v = p.goal;; v = parent[v]) {
        way.push_back(p.poses[v]);
        if (v == p.start) break;
      }
    else
      way.push_back(p.poses[p.goal]);  // the builder keeps only templates whose goal is reached
    std::reverse(way.begin(), way.end());
    out.types.push_back(p.type);
    out.ways.push_back(std::move(way));
    out.roadmaps.push_back(p);
  }
  return out;
}

namespace {

bool way_fits(const geometry::FreeSpace& space, const geometry::Pose2& frame, const std::vector<geometry::Pose2>& way,
              double resolution) {
  geometry::Pose2 previous = geometry::compose(frame, way.front());
  if (!space.is_valid(previous)) return false;
  for (std::size_t k = 1; k < way.size(); ++k) {
    const geometry::Pose2 p = geometry::compose(frame, way[k]);
    if (!space.is_motion_valid(previous, p, resolution)) return false;
    previous = p;
  }
  return true;
}

// Breadth first over the roadmap's edges, each checked in the world when first crossed.
bool roadmap_fits(const geometry::FreeSpace& space, const geometry::Pose2& frame,
                  const templates::ParticipantRoadmap& r, double resolution) {
  std::vector<geometry::Pose2> world;
  world.reserve(r.poses.size());
  for (const auto& p : r.poses) world.push_back(geometry::compose(frame, p));
  if (!space.is_valid(world[r.start]) || !space.is_valid(world[r.goal])) return false;
  std::vector<std::vector<std::uint32_t>> next(r.poses.size());
  for (const auto& [a, b] : r.edges) next[a].push_back(b), next[b].push_back(a);
  std::vector<char> seen(r.poses.size(), 0);
  std::deque<std::uint32_t> queue{r.start};
  seen[r.start] = 1;
  while (!queue.empty()) {
    const auto v = queue.front();
    queue.pop_front();
    if (v == r.goal) return true;
    for (const auto w : next[v]) {
      if (seen[w] || !space.is_valid(world[w]) || !space.is_motion_valid(world[v], world[w], resolution)) continue;
      seen[w] = 1;
      queue.push_back(w);
    }
  }
  return false;
}

}  // namespace

bool template_fits(const TemplateWays& ways, const geometry::Pose2& frame,
                   const std::vector<geometry::FreeSpace>& spaces, double resolution, bool thorough) {
  for (std::size_t i = 0; i < ways.ways.size(); ++i) {
    const auto& space = spaces[ways.types[i]];
    if (way_fits(space, frame, ways.ways[i], resolution)) continue;
    if (!thorough || !roadmap_fits(space, frame, ways.roadmaps[i], resolution)) return false;
  }
  return true;
}

ShoreCoordinate::ShoreCoordinate(std::vector<Shoreline> lines) : lines_(std::move(lines)) {
  double at = 0.0;
  for (const auto& l : lines_) {
    starts_.push_back(at);
    at += l.length();
  }
}

ShorePoint ShoreCoordinate::at(double u) const {
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), u) - starts_.begin());
  const std::size_t line = i == 0 ? 0 : i - 1;
  return lines_[line].at(u - starts_[line]);
}

std::vector<Station> stations_along(const ShoreCoordinate& shore, double spacing, const TemplateWays& ways,
                                    const std::vector<geometry::FreeSpace>& spaces, double resolution) {
  std::vector<Station> out;
  double start = 0.0;
  for (const auto& line : shore.lines()) {
    // Evenly spaced, and at every corner (a headland is often the best place).
    const long n = std::max(1L, static_cast<long>(std::ceil(line.length() / spacing)));
    std::vector<double> at;
    for (long k = 0; k <= n; ++k) at.push_back(line.length() * static_cast<double>(k) / static_cast<double>(n));
    // Corners where the shore turns by more than kCornerTurn, at most as many as the even stations.
    long corners = 0;
    std::vector<double> corner_at;
    for (const double c : line.corners()) {
      const geometry::Point2 p = line.at(c).point;
      const double back = c - 0.25 < 0 && line.closed() ? line.length() + c - 0.25 : c - 0.25;
      const geometry::Point2 before = p - line.at(back).point, after = line.at(c + 0.25).point - p;
      if (before.norm() <= 0 || after.norm() <= 0) continue;
      const double turn = std::acos(std::clamp(before.normalized().dot(after.normalized()), -1.0, 1.0));
      if (turn > kCornerTurn && corners++ < n) at.push_back(c), corner_at.push_back(c);
    }
    std::sort(corner_at.begin(), corner_at.end());
    std::sort(at.begin(), at.end());
    at.erase(std::unique(at.begin(), at.end()), at.end());
    for (const double s : at) {
      Station st;
      st.u = start + s;
      st.frame = line.at(s).frame();
      st.valid = template_fits(ways, st.frame, spaces, resolution);
      st.corner = std::binary_search(corner_at.begin(), corner_at.end(), s);
      if (!st.valid && st.corner) {
        for (double d = kSlideStep; d <= kMaxSlide + 1e-9 && !st.valid; d += kSlideStep)
          for (const double dx : {d, -d})
            if (!st.valid && template_fits(ways, slid(st.frame, dx), spaces, resolution, true))
              st.frame = slid(st.frame, dx), st.valid = true;
      }
      out.push_back(st);
    }
    start += line.length();
  }
  return out;
}

}  // namespace itplan::placement
