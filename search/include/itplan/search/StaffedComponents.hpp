// Which layer components a robot can work in: a task flow may only enter a
// component where some robot starts. Kept between task searches and brought
// up to date from the vertices and edges added since (an online session adds
// a task's nodes at each arrival); found again from scratch only when the
// roadmap may have lost a join (graph::Roadmap::revision).
#pragma once

#include <itplan/graph/Roadmap.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace itplan::search {

class StaffedComponents {
 public:
  // Forbids every task and interaction edge that enters or leaves a layer
  // component where none of `robot_vertices` is: no robot could carry a
  // subtask there. The same robots at every call.
  void forbid_unstaffed(graph::Roadmap& roadmap, const std::vector<graph::VertexId>& robot_vertices);
  // Allows again every edge it forbade, for motions added that may join a
  // component to a robot (appends are otherwise taken to change nothing
  // about the edges forbidden before); the next call finds them afresh.
  void reopen(graph::Roadmap& roadmap);
  // The roadmap dropped edges (graph::Roadmap::compact returned `to`): the
  // edges it forbade keep being its own, under their new ids.
  void renumber(const std::vector<std::uint32_t>& to);

 private:
  graph::VertexId root(graph::VertexId v);
  void join_new_edges(const graph::Roadmap& roadmap);

  std::vector<graph::VertexId> parent_;  // union-find over the usable motion edges
  std::size_t edges_seen_ = 0;           // edges [0, edges_seen_) are joined and checked
  std::optional<std::uint64_t> revision_;
  std::vector<graph::Edge> forbidden_;  // by this, since the roadmap was last rewound
};

// The same, found from scratch.
void forbid_unstaffed_components(graph::Roadmap& roadmap, const std::vector<graph::VertexId>& robot_vertices);

}  // namespace itplan::search
