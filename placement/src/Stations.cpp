#include <itplan/placement/Stations.hpp>

#include <itplan/graph/Roadmap.hpp>

#include <algorithm>
#include <cmath>
#include <deque>

namespace itplan::placement {
namespace {
constexpr double kCornerTurn = 0.15;  // radians (about 9 degrees): a corner worth a station of its own
}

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
  }
  return out;
}

bool template_fits(const TemplateWays& ways, const geometry::Pose2& frame,
                   const std::vector<geometry::FreeSpace>& spaces, double resolution) {
  for (std::size_t i = 0; i < ways.ways.size(); ++i) {
    const auto& space = spaces[ways.types[i]];
    const auto& way = ways.ways[i];
    geometry::Pose2 previous = geometry::compose(frame, way.front());
    if (!space.is_valid(previous)) return false;
    for (std::size_t k = 1; k < way.size(); ++k) {
      const geometry::Pose2 p = geometry::compose(frame, way[k]);
      if (!space.is_motion_valid(previous, p, resolution)) return false;
      previous = p;
    }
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
    for (const double c : line.corners()) {
      const geometry::Point2 p = line.at(c).point;
      const geometry::Point2 before = p - line.at(c - 0.25).point, after = line.at(c + 0.25).point - p;
      if (before.norm() <= 0 || after.norm() <= 0) continue;
      const double turn = std::acos(std::clamp(before.normalized().dot(after.normalized()), -1.0, 1.0));
      if (turn > kCornerTurn && corners++ < n) at.push_back(c);
    }
    std::sort(at.begin(), at.end());
    at.erase(std::unique(at.begin(), at.end()), at.end());
    for (const double s : at) {
      Station st;
      st.u = start + s;
      st.frame = line.at(s).frame();
      st.valid = template_fits(ways, st.frame, spaces, resolution);
      out.push_back(st);
    }
    start += line.length();
  }
  return out;
}

}  // namespace itplan::placement
