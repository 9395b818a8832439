// The typed multigraph every roadmap lives in: agent-type layers, template
// tiles, interaction edges and task nodes in one directed graph (Section IV-D
// of the Interaction Templates report: the combined roadmap). Plain
// VertexData and EdgeData bundled into a Boost.Graph adjacency_list.
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <boost/graph/adjacency_list.hpp>

#include <cstdint>
#include <limits>
#include <vector>

namespace itplan::graph {

using VertexId = std::uint32_t;
inline constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

enum class VertexRole : std::uint8_t { roadmap, template_vertex, interaction, task_start, task_goal };
enum class EdgeKind : std::uint8_t { motion, interaction, task };
enum class Verdict : std::uint8_t { unchecked, valid, invalid };

struct VertexData {
  int layer = -1;  // agent type index; -1 for task nodes
  geometry::Pose2 pose;
  VertexRole role = VertexRole::roadmap;
  int template_index = -1;  // for template and interaction vertices
  int placement = -1;
  int participant = -1;
  int task = -1;  // for task nodes
};

struct EdgeData {
  EdgeKind kind = EdgeKind::motion;
  double weight = 0.0;       // seconds
  int template_index = -1;   // interaction edges
  int placement = -1;        // interaction edges
  std::uint32_t motion = kNone;  // motion edges: the verdict both directions share
  bool forbidden = false;    // taken out of the search (e.g. an option no robot can staff)
};

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, VertexData, EdgeData>;
using Edge = Graph::edge_descriptor;

class Roadmap {
 public:
  VertexId add_vertex(const VertexData& data);
  // Both directions, sharing one lazily computed verdict. Returns the motion id.
  std::uint32_t add_motion(VertexId a, VertexId b, double weight);
  Edge add_edge(VertexId from, VertexId to, const EdgeData& data);

  std::size_t num_vertices() const { return boost::num_vertices(graph_); }
  std::size_t num_edges() const { return boost::num_edges(graph_); }
  const VertexData& vertex(VertexId v) const { return graph_[v]; }
  const EdgeData& edge(const Edge& e) const { return graph_[e]; }
  VertexId source(const Edge& e) const { return static_cast<VertexId>(boost::source(e, graph_)); }
  VertexId target(const Edge& e) const { return static_cast<VertexId>(boost::target(e, graph_)); }

  Verdict verdict(const Edge& e) const;
  void set_verdict(std::uint32_t motion, Verdict v) { verdicts_.at(motion) = v; }
  std::size_t num_motions() const { return verdicts_.size(); }
  void forbid(const Edge& e) { graph_[e].forbidden = true; }
  void allow(const Edge& e) { graph_[e].forbidden = false; }
  // Takes over what `later` (a copy of this roadmap that grew since) has
  // learnt about this roadmap's motions.
  void adopt_verdicts(const Roadmap& later);

  // Whether a search may use the edge: not forbidden and not found invalid.
  bool usable(const Edge& e) const { return !graph_[e].forbidden && verdict(e) != Verdict::invalid; }

  // For the algorithms of the search module; callers of search never see it.
  const Graph& bgl() const { return graph_; }

 private:
  Graph graph_;
  std::vector<Verdict> verdicts_;
};

}  // namespace itplan::graph
