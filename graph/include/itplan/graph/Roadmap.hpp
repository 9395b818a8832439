// The typed multigraph every roadmap lives in: agent-type layers, template
// tiles, interaction edges and task nodes in one directed graph (Section IV-D
// of the Interaction Templates report: the combined roadmap).
//
// Stored compactly, because a combined roadmap reaches millions of edges:
// vertices and edges in arrays indexed by id, each vertex's out-edges as
// (target, edge id) pairs, and a byte per edge saying whether a search may use
// it, so that the search's inner loop touches little memory: 51.5 bytes a
// directed edge (its data 24, ends 8, out-entry 16, flags 1, half a motion's
// verdict and first edge 2.5). Boost.Graph's adjacency_list, used before,
// allocates every edge's properties on the heap: 64 bytes a directed edge at
// least. BGL's algorithms still run on it through graph/BoostGraph.hpp.
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace itplan::graph {

using VertexId = std::uint32_t;
inline constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

enum class VertexRole : std::uint8_t { roadmap, template_vertex, interaction, task_start, task_goal };
enum class EdgeKind : std::uint8_t { motion, interaction, task };
enum class Verdict : std::uint8_t { unchecked, valid, invalid };

struct VertexData {
  geometry::Pose2 pose;
  int layer = -1;  // agent type index; -1 for task nodes
  VertexRole role = VertexRole::roadmap;
  int template_index = -1;  // for template and interaction vertices
  int placement = -1;
  int participant = -1;
  int task = -1;  // for task nodes
};

struct EdgeData {
  double weight = 0.0;           // seconds
  int template_index = -1;       // interaction edges
  int placement = -1;            // interaction edges
  std::uint32_t motion = kNone;  // motion edges: the verdict both directions share
  EdgeKind kind = EdgeKind::motion;
  bool forbidden = false;  // taken out of the search (e.g. an option no robot can staff)
};

// A directed edge, by its id (the order edges were added in).
struct Edge {
  std::uint32_t id = kNone;
  friend bool operator==(Edge, Edge) = default;
};

// An out-edge as a search reads it: where it leads, which edge, and its
// weight (kept here as well as in EdgeData, so that relaxing an edge reads
// one contiguous entry).
struct OutEdge {
  VertexId target;
  Edge edge;
  double weight;
};

// Every edge id in order, for range-for.
class EdgeRange {
 public:
  struct iterator {
    std::uint32_t id;
    Edge operator*() const { return Edge{id}; }
    iterator& operator++() {
      ++id;
      return *this;
    }
    bool operator==(const iterator&) const = default;
  };
  explicit EdgeRange(std::uint32_t count) : count_(count) {}
  iterator begin() const { return {0}; }
  iterator end() const { return {count_}; }

 private:
  std::uint32_t count_;
};

class Roadmap {
 public:
  VertexId add_vertex(const VertexData& data);
  // Both directions (consecutive edge ids), sharing one lazily computed
  // verdict: a motion that is the same driven either way. Returns the motion id.
  std::uint32_t add_motion(VertexId a, VertexId b, double weight);
  // One direction only, with its own verdict: a car that cannot reverse
  // drives another curve from b to a, or none.
  std::uint32_t add_one_way_motion(VertexId a, VertexId b, double weight);
  Edge add_edge(VertexId from, VertexId to, const EdgeData& data);
  // Room for this many in all.
  void reserve(std::size_t vertices, std::size_t edges, std::size_t motions);
  // Room for `extra` more out-edges of v.
  void reserve_out_edges(VertexId v, std::size_t extra) { out_[v].reserve(out_[v].size() + extra); }

  std::size_t num_vertices() const { return vertices_.size(); }
  std::size_t num_edges() const { return edges_.size(); }
  const VertexData& vertex(VertexId v) const { return vertices_[v]; }
  const EdgeData& edge(Edge e) const { return edges_[e.id]; }
  VertexId source(Edge e) const { return sources_[e.id]; }
  VertexId target(Edge e) const { return targets_[e.id]; }
  std::span<const OutEdge> out_edges(VertexId v) const { return out_[v]; }
  EdgeRange edges() const { return EdgeRange(static_cast<std::uint32_t>(edges_.size())); }
  // Whether an edge leads from a to b.
  bool joined(VertexId a, VertexId b) const;

  Verdict verdict(Edge e) const;
  void set_verdict(std::uint32_t motion, Verdict v);
  std::size_t num_motions() const { return verdicts_.size(); }
  // The edge from the motion's first end to its second.
  Edge motion_edge(std::uint32_t motion) const { return Edge{motion_edges_[motion]}; }
  void forbid(Edge e);
  void allow(Edge e);

  // What the roadmap holds at one moment, to return to later.
  struct Mark {
    std::size_t vertices = 0, edges = 0, motions = 0;
    std::vector<std::uint32_t> forbidden;  // edges forbidden then
    std::size_t compactions = 0;           // compact() calls before it
  };
  Mark mark() const;
  // Removes every vertex, edge and motion added since the mark and forbids
  // exactly the edges forbidden then; keeps the verdicts learnt since about
  // the motions it had. Vertices and edges are only ever appended, so this
  // is a truncation (instead of keeping a copy of the whole roadmap).
  void rewind(const Mark& mark);

  // Takes the vertices out of every search for good: no edge leads to or
  // from them any more (their data stays, so paths through them can still
  // be read). For an online session's task nodes once no task will use
  // them: the edges they added to the layers' vertices slow every search.
  // Vertices added after a mark that is rewound to later are all it may
  // take (a rewind does not bring edges back).
  void detach(const std::vector<VertexId>& vertices);
  bool detached(VertexId v) const { return v < detached_.size() && detached_[v]; }
  // Drops the edges detach() took out from the arrays, so that a roadmap
  // does not grow with what it has detached (a day's session detaches
  // three quarters of its edges). The edges after them get lower ids, in
  // order; motions keep theirs (a dropped motion has no edge: motion_edge
  // is kNone). Returns each old edge id's new one (kNone for a dropped
  // edge): whoever holds edge ids renumbers them with it. A mark taken
  // before stays good when no edge before its end was dropped (rewind
  // throws UsageError otherwise).
  std::vector<std::uint32_t> compact();

  // Whether a search may use the edge: not forbidden and not found invalid.
  bool usable(Edge e) const { return (flags_[e.id] & kBlocked) == 0; }
  // ... and, with motion_only, a motion edge: one byte read either way.
  bool usable(Edge e, bool motion_only) const {
    return (flags_[e.id] & (motion_only ? kBlocked | kNotMotion : kBlocked)) == 0;
  }

  // Changes whenever the usable motion edges may have lost a join, or a
  // blocked edge was opened again: a motion's verdict turned to or from
  // invalid, a motion edge forbidden, any edge allowed, a rewind. Appending
  // leaves it (num_vertices and num_edges tell that), as does forbidding
  // other edges: what is derived from connectivity can then be brought up
  // to date from the new edges alone.
  std::uint64_t revision() const { return revision_; }

  // Bytes the roadmap's data occupies (sizes; a vector's spare capacity,
  // never written, costs address space rather than memory).
  std::size_t memory_bytes() const;

 private:
  // kDetached: an end was detached (kept out of components and searches that read the flags).
  static constexpr std::uint8_t kForbidden = 1, kInvalid = 2, kDetached = 8,
                                kBlocked = kForbidden | kInvalid | kDetached, kNotMotion = 4;

  std::vector<VertexData> vertices_;
  std::vector<std::vector<OutEdge>> out_;
  std::vector<EdgeData> edges_;
  std::vector<VertexId> sources_, targets_;
  std::vector<std::uint8_t> flags_;            // per edge: kForbidden | kInvalid | kNotMotion
  std::vector<Verdict> verdicts_;              // per motion
  std::vector<std::uint32_t> motion_edges_;    // per motion: its first edge (the way back, if any, follows)
  std::vector<char> detached_;                 // per vertex, once any was detached
  std::vector<std::uint32_t> compacted_from_;  // per compact(): the first edge id it changed
  std::uint64_t revision_ = 0;
};

}  // namespace itplan::graph
