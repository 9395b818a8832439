#include <itplan/placement/TravelTimes.hpp>

#include <itplan/geometry/Motion.hpp>
#include <itplan/graph/Components.hpp>
#include <itplan/templates/CombinedRoadmap.hpp>

#include <itplan/graph/LazySearch.hpp>
#include <map>
#include <utility>

namespace itplan::placement {

struct TravelTimes::Impl {
  const scenario::Scenario& scenario;
  const std::vector<geometry::FreeSpace>& spaces;
  templates::CombinedRoadmap combined;
  std::vector<graph::VertexId> component;
  std::vector<char> staffed;  // per component root
  struct Point {
    int type;
    graph::VertexId vertex;
    double offset;  // seconds from the pose to its vertex
  };
  std::vector<Point> points;
  std::vector<std::vector<double>> table;  // [a][b]

  Impl(const scenario::Scenario& s, const std::vector<geometry::FreeSpace>& sp) : scenario(s), spaces(sp) {}

  // Every edge was checked up front, so usable motion edges are valid ones.
  std::vector<double> dijkstra(graph::VertexId source, const core::StopCondition& stop) const {
    return graph::distances_from(combined.roadmap, source, graph::EdgeFilter{.motion_only = true}, stop);
  }
};

TravelTimes::TravelTimes(const scenario::Scenario& scenario, const std::vector<geometry::FreeSpace>& spaces,
                         std::uint64_t seed, const core::StopCondition& stop)
    : impl_(std::make_unique<Impl>(scenario, spaces)) {
  templates::CombinedRoadmapInput in;
  in.types = &scenario.agent_types;
  in.spaces = &spaces;
  const std::vector<templates::BuiltTemplate> none;
  in.templates = &none;
  for (const auto& r : scenario.robots) in.anchors.push_back({scenario.agent_type_index(r.type), r.start});
  in.prm = scenario.planner.prm;
  in.seed = seed;
  in.stop = stop;
  impl_->combined = templates::build_combined_roadmap(in);
  graph::Roadmap& roadmap = impl_->combined.roadmap;
  std::vector<const geometry::FreeSpace*> by_layer;
  for (const auto& space : spaces) by_layer.push_back(&space);
  graph::check_motions(roadmap, by_layer, scenario.planner.prm.resolution, stop);
  impl_->component = graph::motion_components(roadmap);
  impl_->staffed.assign(roadmap.num_vertices(), 0);
  for (const auto v : impl_->combined.anchor_vertices) impl_->staffed[impl_->component[v]] = 1;
}

TravelTimes::~TravelTimes() = default;
TravelTimes::TravelTimes(TravelTimes&&) noexcept = default;

int TravelTimes::add_way(int type, const std::vector<geometry::Pose2>& way) {
  Impl& m = *impl_;
  const auto& agent = m.scenario.agent_types[type];
  int best = -1;
  double rest = 0.0;  // along the way from pose k to its end
  for (std::size_t k = way.size(); k-- > 0;) {
    if (k + 1 < way.size()) rest += geometry::motion_duration(agent, way[k], way[k + 1]);
    const int id = add_pose(type, way[k]);
    if (id < 0) continue;
    m.points[id].offset += rest;
    if (best < 0 || m.points[id].offset < m.points[best].offset) {
      if (best >= 0)
        m.points[best] = m.points[id];
      else
        best = id;
    }
    if (id != best) m.points.pop_back();  // keep one point per way
  }
  return best;
}

int TravelTimes::add_pose(int type, const geometry::Pose2& pose) {
  Impl& m = *impl_;
  if (!m.spaces[type].is_valid(pose)) return -1;
  const auto& roadmap = m.combined.roadmap;
  const auto& agent = m.scenario.agent_types[type];
  const std::size_t k = static_cast<std::size_t>(std::max(1L, m.scenario.planner.prm.k));
  for (const auto v : m.combined.layers[type]->nearest(pose, k)) {
    if (!m.staffed[m.component[v]]) continue;
    const geometry::Pose2& q = roadmap.vertex(v).pose;
    if (!m.spaces[type].is_motion_valid(pose, q, m.scenario.planner.prm.resolution)) continue;
    m.points.push_back({type, v, geometry::motion_duration(agent, pose, q)});
    return static_cast<int>(m.points.size()) - 1;
  }
  return -1;
}

void TravelTimes::compute(const core::StopCondition& stop) {
  Impl& m = *impl_;
  const std::size_t n = m.points.size();
  m.table.assign(n, std::vector<double>(n, kUnreachable));
  // One search per roadmap vertex, however many points join the roadmap there.
  std::map<graph::VertexId, std::vector<std::size_t>> at_vertex;
  for (std::size_t a = 0; a < n; ++a) at_vertex[m.points[a].vertex].push_back(a);
  for (const auto& [vertex, sharing] : at_vertex) {
    const std::vector<double> d = m.dijkstra(vertex, stop);
    for (const std::size_t a : sharing) {
      for (std::size_t b = 0; b < n; ++b) {
        if (m.points[b].type != m.points[a].type) continue;
        const double via = d[m.points[b].vertex];
        if (via < kUnreachable) m.table[a][b] = m.points[a].offset + via + m.points[b].offset;
      }
      m.table[a][a] = 0.0;
    }
  }
}

double TravelTimes::time(int a, int b) const {
  if (a < 0 || b < 0) return kUnreachable;
  return impl_->table[a][b];
}

}  // namespace itplan::placement
