// The roadmap as a Boost.Graph graph, so that users run BGL's algorithms on
// it (README, "Boost.Graph"): graph_traits make itplan::graph::Roadmap a
// VertexListGraph, IncidenceGraph and EdgeListGraph with vertex ids as
// vertices and Edge as edges; get(boost::vertex_index, g), get(boost::edge_index,
// g) and get(boost::edge_weight, g) give the property maps BGL's algorithms ask
// for. No copy is made: the iterators walk the roadmap's own arrays.
//
//   #include <itplan/graph/BoostGraph.hpp>
//   std::vector<double> d(g.num_vertices());
//   boost::dijkstra_shortest_paths(g, source, boost::distance_map(d.data()));
//
// Every edge is seen, those forbidden or found invalid too; a
// boost::filtered_graph with UsableEdges (or UsableMotions: one agent type's
// drivable graph) sees what the library's searches see. Motions are stored in
// both directions, so the motion graph is symmetric, and BGL's two-argument
// connected_components (a depth-first search) gives its components.
// The library's own searches do not use this header (bench/search.cpp
// measures them against BGL's astar_search).
#pragma once

#include <itplan/graph/Roadmap.hpp>

#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/transform_iterator.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <cstdint>
#include <utility>

namespace itplan::graph {

// The traversals this adaptor offers.
struct RoadmapTraversal : boost::vertex_list_graph_tag, boost::incidence_graph_tag, boost::edge_list_graph_tag {};

namespace bgl_detail {
struct OutEntryToEdge {
  Edge operator()(const OutEdge& out) const { return out.edge; }
};
struct IdToEdge {
  Edge operator()(std::uint32_t id) const { return Edge{id}; }
};
}  // namespace bgl_detail

using RoadmapVertexIterator = boost::counting_iterator<VertexId>;
using RoadmapOutEdgeIterator = boost::transform_iterator<bgl_detail::OutEntryToEdge, const OutEdge*, Edge, Edge>;
using RoadmapEdgeIterator =
    boost::transform_iterator<bgl_detail::IdToEdge, boost::counting_iterator<std::uint32_t>, Edge, Edge>;

// BGL's free functions, found by argument-dependent lookup.
inline VertexId source(Edge e, const Roadmap& g) { return g.source(e); }
inline VertexId target(Edge e, const Roadmap& g) { return g.target(e); }
inline std::pair<RoadmapOutEdgeIterator, RoadmapOutEdgeIterator> out_edges(VertexId v, const Roadmap& g) {
  const auto out = g.out_edges(v);
  return {RoadmapOutEdgeIterator(out.data()), RoadmapOutEdgeIterator(out.data() + out.size())};
}
inline std::size_t out_degree(VertexId v, const Roadmap& g) { return g.out_edges(v).size(); }
inline std::pair<RoadmapVertexIterator, RoadmapVertexIterator> vertices(const Roadmap& g) {
  return {RoadmapVertexIterator(0), RoadmapVertexIterator(static_cast<VertexId>(g.num_vertices()))};
}
inline std::size_t num_vertices(const Roadmap& g) { return g.num_vertices(); }
inline std::pair<RoadmapEdgeIterator, RoadmapEdgeIterator> edges(const Roadmap& g) {
  return {RoadmapEdgeIterator(boost::counting_iterator<std::uint32_t>(0)),
          RoadmapEdgeIterator(boost::counting_iterator<std::uint32_t>(static_cast<std::uint32_t>(g.num_edges())))};
}
inline std::size_t num_edges(const Roadmap& g) { return g.num_edges(); }

// An edge's weight (seconds), read from the roadmap.
class RoadmapWeightMap {
 public:
  using key_type = Edge;
  using value_type = double;
  using reference = double;
  using category = boost::readable_property_map_tag;
  explicit RoadmapWeightMap(const Roadmap& g) : g_(&g) {}
  friend double get(const RoadmapWeightMap& m, Edge e) { return m.g_->edge(e).weight; }

 private:
  const Roadmap* g_;
};

// An edge's id, 0 to num_edges() - 1: for edge-indexed property maps.
struct RoadmapEdgeIndexMap {
  using key_type = Edge;
  using value_type = std::uint32_t;
  using reference = std::uint32_t;
  using category = boost::readable_property_map_tag;
  friend std::uint32_t get(const RoadmapEdgeIndexMap&, Edge e) { return e.id; }
};

inline boost::typed_identity_property_map<VertexId> get(boost::vertex_index_t, const Roadmap&) { return {}; }
inline RoadmapEdgeIndexMap get(boost::edge_index_t, const Roadmap&) { return {}; }
inline RoadmapWeightMap get(boost::edge_weight_t, const Roadmap& g) { return RoadmapWeightMap(g); }
inline VertexId get(boost::vertex_index_t, const Roadmap&, VertexId v) { return v; }
inline double get(boost::edge_weight_t, const Roadmap& g, Edge e) { return g.edge(e).weight; }

// Edge predicates for boost::filtered_graph.
struct UsableEdges {
  const Roadmap* g = nullptr;
  bool operator()(Edge e) const { return g->usable(e); }
};
struct UsableMotions {
  const Roadmap* g = nullptr;
  bool operator()(Edge e) const { return g->usable(e, /*motion_only=*/true); }
};

}  // namespace itplan::graph

namespace boost {

template <>
struct graph_traits<itplan::graph::Roadmap> {
  using vertex_descriptor = itplan::graph::VertexId;
  using edge_descriptor = itplan::graph::Edge;
  using directed_category = directed_tag;
  using edge_parallel_category = allow_parallel_edge_tag;
  using traversal_category = itplan::graph::RoadmapTraversal;
  using vertex_iterator = itplan::graph::RoadmapVertexIterator;
  using out_edge_iterator = itplan::graph::RoadmapOutEdgeIterator;
  using edge_iterator = itplan::graph::RoadmapEdgeIterator;
  using adjacency_iterator = void;
  using in_edge_iterator = void;
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  using degree_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return itplan::graph::kNone; }
};

template <>
struct property_map<itplan::graph::Roadmap, vertex_index_t> {
  using type = typed_identity_property_map<itplan::graph::VertexId>;
  using const_type = type;
};
template <>
struct property_map<itplan::graph::Roadmap, edge_index_t> {
  using type = itplan::graph::RoadmapEdgeIndexMap;
  using const_type = type;
};
template <>
struct property_map<itplan::graph::Roadmap, edge_weight_t> {
  using type = itplan::graph::RoadmapWeightMap;
  using const_type = type;
};

}  // namespace boost
