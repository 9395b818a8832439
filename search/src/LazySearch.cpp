#include <itplan/search/LazySearch.hpp>

#include <boost/graph/astar_search.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>

#include <cmath>
#include <limits>

namespace itplan::search {
namespace {

using graph::Edge;
using graph::VertexId;

struct Usable {
  const graph::Roadmap* roadmap = nullptr;
  EdgeFilter filter;
  bool operator()(const Edge& e) const {
    if (!roadmap->usable(e)) return false;
    return !filter.motion_only || roadmap->edge(e).kind == graph::EdgeKind::motion;
  }
};

using Filtered = boost::filtered_graph<graph::Graph, Usable>;

struct FoundTarget {};

// Records the edge each vertex was last reached by, and stops at the target.
template <class Base>
struct TargetVisitor : Base {
  VertexId target = 0;
  std::vector<Edge>* reached_by = nullptr;
  const geometry::StopCondition* stop = nullptr;
  long examined = 0;
  template <class G>
  void examine_vertex(typename boost::graph_traits<G>::vertex_descriptor v, const G&) {
    if (v == target) throw FoundTarget{};
    if (++examined % 1024 == 0) stop->check();
  }
  template <class G>
  void edge_relaxed(const Edge& e, const G& g) {
    (*reached_by)[boost::target(e, g)] = e;
  }
};

struct HeuristicAdapter : boost::astar_heuristic<Filtered, double> {
  const Heuristic* h = nullptr;
  double operator()(std::size_t v) const { return (*h)(static_cast<VertexId>(v)); }
};

// One search on the usable edges; the path and its cost, or not found.
Path search_once(const graph::Roadmap& roadmap, VertexId source, VertexId target, SearchAlgorithm algorithm,
                 const Heuristic& heuristic, EdgeFilter filter, const geometry::StopCondition& stop) {
  const Filtered g(roadmap.bgl(), Usable{&roadmap, filter});
  const std::size_t n = roadmap.num_vertices();
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<Edge> reached_by(n);
  const auto index = get(boost::vertex_index, roadmap.bgl());
  const auto dist_map = boost::make_iterator_property_map(distance.begin(), index);
  const auto weight = get(&graph::EdgeData::weight, roadmap.bgl());
  bool found = false;
  try {
    if (algorithm == SearchAlgorithm::astar && heuristic) {
      TargetVisitor<boost::default_astar_visitor> vis;
      vis.target = target;
      vis.reached_by = &reached_by;
      vis.stop = &stop;
      HeuristicAdapter h;
      h.h = &heuristic;
      std::vector<double> rank(n, std::numeric_limits<double>::infinity());
      boost::astar_search(g, source, h,
                          boost::visitor(vis).distance_map(dist_map).weight_map(weight).rank_map(
                              boost::make_iterator_property_map(rank.begin(), index)));
    } else {
      TargetVisitor<boost::default_dijkstra_visitor> vis;
      vis.target = target;
      vis.reached_by = &reached_by;
      vis.stop = &stop;
      boost::dijkstra_shortest_paths(g, source, boost::visitor(vis).distance_map(dist_map).weight_map(weight));
    }
  } catch (const FoundTarget&) {
    found = true;
  }
  Path path;
  path.searches = 1;
  if (!found && source != target) return path;
  path.found = true;
  path.cost = source == target ? 0.0 : distance[target];
  for (VertexId v = target; v != source;) {
    const Edge e = reached_by[v];
    path.edges.push_back(e);
    path.vertices.push_back(v);
    v = roadmap.source(e);
  }
  path.vertices.push_back(source);
  std::reverse(path.vertices.begin(), path.vertices.end());
  std::reverse(path.edges.begin(), path.edges.end());
  return path;
}

}  // namespace

Heuristic drive_time_bound(const graph::Roadmap& roadmap, graph::VertexId target, double speed) {
  const geometry::Pose2 goal = roadmap.vertex(target).pose;
  return [&roadmap, goal, speed](VertexId v) {
    const auto& p = roadmap.vertex(v).pose;
    return std::hypot(p.x - goal.x, p.y - goal.y) / speed;
  };
}

bool EdgeValidator::validate(graph::Roadmap& roadmap, const Edge& e) {
  const graph::Verdict v = roadmap.verdict(e);
  if (v != graph::Verdict::unchecked) return v == graph::Verdict::valid;
  const graph::VertexData& a = roadmap.vertex(roadmap.source(e));
  const graph::VertexData& b = roadmap.vertex(roadmap.target(e));
  ++checks_;
  const bool ok = (*spaces_)[a.layer].is_motion_valid(a.pose, b.pose, resolution_);
  roadmap.set_verdict(roadmap.edge(e).motion, ok ? graph::Verdict::valid : graph::Verdict::invalid);
  return ok;
}

Path lazy_shortest_path(graph::Roadmap& roadmap, VertexId source, VertexId target, EdgeValidator& validator,
                        SearchAlgorithm algorithm, const Heuristic& heuristic, EdgeFilter filter,
                        const geometry::StopCondition& stop) {
  int searches = 0;
  for (;;) {
    stop.check();
    Path path = search_once(roadmap, source, target, algorithm, heuristic, filter, stop);
    path.searches = ++searches;
    if (!path.found) return path;
    // Check the whole path, not only up to the first invalid edge: its other
    // verdicts serve the next search.
    bool valid = true;
    for (const Edge& e : path.edges) valid = validator.validate(roadmap, e) && valid;
    if (valid) return path;
  }
}

}  // namespace itplan::search
