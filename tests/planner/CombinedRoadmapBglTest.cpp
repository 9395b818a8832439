// The roadmap as a Boost.Graph graph: BGL's own Dijkstra and connected
// components, run on real combined roadmaps through graph/BoostGraph.hpp,
// agree with the library's search and components.
#include "support/Planning.hpp"

#include <itplan/core/Rng.hpp>
#include <itplan/graph/BoostGraph.hpp>
#include <itplan/graph/Components.hpp>
#include <itplan/graph/LazySearch.hpp>
#include <itplan/planner/Planner.hpp>

#include <boost/graph/connected_components.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/graph_concepts.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <map>

namespace itplan::test {
namespace {

BOOST_CONCEPT_ASSERT((boost::VertexListGraphConcept<graph::Roadmap>));
BOOST_CONCEPT_ASSERT((boost::IncidenceGraphConcept<graph::Roadmap>));
BOOST_CONCEPT_ASSERT((boost::EdgeListGraphConcept<graph::Roadmap>));
BOOST_CONCEPT_ASSERT(
    (boost::ReadablePropertyMapConcept<boost::property_map<graph::Roadmap, boost::edge_weight_t>::type, graph::Edge>));

// What BGL's Dijkstra leaves at a vertex it does not reach (its default "infinity").
constexpr double kUnreached = std::numeric_limits<double>::max();

// A scenario's combined roadmap after one query (task nodes in it), with
// every motion checked, so that usable edges are the valid ones.
struct Checked {
  planner::Planner planner;
  graph::Roadmap roadmap;
};

Checked checked_roadmap(const std::string& name) {
  io::LoadedScenario loaded = io::load_scenario_text(example(name), name + ".yaml");
  planner::Planner planner(std::move(loaded.scenario), std::move(loaded.free_spaces), 7);
  EXPECT_EQ(planner.build(), planner::Status::solved);
  planner.plan();
  graph::Roadmap roadmap = planner.roadmap();
  std::vector<const geometry::FreeSpace*> spaces;
  for (const auto& s : planner.free_spaces()) spaces.push_back(&s);
  graph::check_motions(roadmap, spaces, planner.scenario().planner.prm.resolution);
  return {std::move(planner), std::move(roadmap)};
}

class BoostGraph : public ::testing::TestWithParam<const char*> {};

TEST_P(BoostGraph, DijkstraAgreesWithTheLibrarySearch) {
  Checked c = checked_roadmap(GetParam());
  graph::Roadmap& g = c.roadmap;
  ASSERT_EQ(num_vertices(g), g.num_vertices());  // BGL's free functions, by ADL
  ASSERT_EQ(num_edges(g), g.num_edges());
  const std::vector<geometry::FreeSpace>& spaces = c.planner.free_spaces();
  graph::EdgeValidator validator(spaces, c.planner.scenario().planner.prm.resolution);

  // Within one layer: drives, as the auction and the schedule ask.
  const boost::filtered_graph<graph::Roadmap, graph::UsableMotions> motions(g, graph::UsableMotions{&g});
  core::Rng rng(11);
  int reached = 0;
  for (int pair = 0; pair < 20; ++pair) {
    const auto source = static_cast<graph::VertexId>(rng.below(g.num_vertices()));
    std::vector<double> d(g.num_vertices());
    boost::dijkstra_shortest_paths(motions, source, boost::distance_map(d.data()));
    for (int k = 0; k < 5; ++k) {
      const auto target = static_cast<graph::VertexId>(rng.below(g.num_vertices()));
      const graph::Path ours = graph::lazy_shortest_path(g, source, target, validator, graph::SearchAlgorithm::dijkstra,
                                                         {}, graph::EdgeFilter{.motion_only = true});
      ASSERT_EQ(ours.found, d[target] < kUnreached) << source << " -> " << target;
      if (!ours.found) continue;
      EXPECT_NEAR(ours.cost, d[target], 1e-9 * (1 + d[target]));
      ++reached;
    }
  }
  EXPECT_GT(reached, 10);
  EXPECT_EQ(validator.checks(), 0);  // every motion was checked before

  // Over every layer and hand-off: the task flow's cost from the task start node.
  const search::TaskNodes& nodes = c.planner.task_nodes().at(0);
  const boost::filtered_graph<graph::Roadmap, graph::UsableEdges> usable(g, graph::UsableEdges{&g});
  std::vector<double> d(g.num_vertices());
  boost::dijkstra_shortest_paths(usable, nodes.start, boost::distance_map(d.data()));
  const graph::Path flow =
      graph::lazy_shortest_path(g, nodes.start, nodes.goal, validator, graph::SearchAlgorithm::dijkstra, {});
  ASSERT_TRUE(flow.found);
  EXPECT_NEAR(flow.cost, d[nodes.goal], 1e-9 * d[nodes.goal]);
}

TEST_P(BoostGraph, ConnectedComponentsAgreeWithTheLibrary) {
  const Checked c = checked_roadmap(GetParam());
  const graph::Roadmap& g = c.roadmap;
  const boost::filtered_graph<graph::Roadmap, graph::UsableMotions> motions(g, graph::UsableMotions{&g});
  std::vector<int> bgl(g.num_vertices(), -1);
  const int count = boost::connected_components(motions, bgl.data());
  const std::vector<graph::VertexId> ours = graph::motion_components(g);
  // The same partition: each BGL label is one of ours and the other way round.
  std::map<int, graph::VertexId> to_ours;
  std::map<graph::VertexId, int> to_bgl;
  for (graph::VertexId v = 0; v < g.num_vertices(); ++v) {
    EXPECT_EQ(to_ours.try_emplace(bgl[v], ours[v]).first->second, ours[v]) << "vertex " << v;
    EXPECT_EQ(to_bgl.try_emplace(ours[v], bgl[v]).first->second, bgl[v]) << "vertex " << v;
  }
  EXPECT_EQ(static_cast<std::size_t>(count), to_bgl.size());
  EXPECT_GT(count, 1);  // task nodes alone, and a layer per type at least
}

TEST(BoostGraphMaps, WeightAndIndexMapsReadTheRoadmap) {
  const Checked c = checked_roadmap("river");
  const graph::Roadmap& g = c.roadmap;
  const auto weight = get(boost::edge_weight, g);
  const auto index = get(boost::edge_index, g);
  std::size_t seen = 0;
  for (auto [e, end] = edges(g); e != end; ++e, ++seen) {
    EXPECT_EQ(get(weight, *e), g.edge(*e).weight);
    EXPECT_EQ(get(index, *e), (*e).id);
    EXPECT_EQ(source(*e, g), g.source(*e));
  }
  EXPECT_EQ(seen, g.num_edges());
  const auto vertex_index = get(boost::vertex_index, g);
  EXPECT_EQ(get(vertex_index, graph::VertexId{42}), 42u);
  std::size_t out = 0;
  for (auto [e, end] = out_edges(graph::VertexId{0}, g); e != end; ++e, ++out) EXPECT_EQ(source(*e, g), 0u);
  EXPECT_EQ(out, out_degree(graph::VertexId{0}, g));
}

INSTANTIATE_TEST_SUITE_P(Examples, BoostGraph, ::testing::Values("river", "field", "lake", "harbour"));

}  // namespace
}  // namespace itplan::test
