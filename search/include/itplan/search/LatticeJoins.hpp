// Where a car type's sampled layer leaves hand-off poses that no robot of
// the type can drive to (a way that needs room to turn, which random joins
// missed), the type's state lattice (graph/Lattice.hpp) is searched between
// them, and each way found is added to the layer as checked motions: a task
// flow searched again then finds it. A search that expands all it can reach
// without a way proves there is none on the lattice, which the message of a
// task still infeasible says.
// Not in the paper: its layers are sampled only.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/graph/Lattice.hpp>
#include <itplan/graph/LazySearch.hpp>
#include <itplan/graph/Roadmap.hpp>
#include <itplan/search/Auction.hpp>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace itplan::search {

// The vertices of the type's layer its robots (fleet.at) can drive to over
// usable motion edges, checking each unchecked edge with `validator` first
// (none: taken as valid); empty when the type has no robots.
std::vector<char> reached_by_robots(graph::Roadmap& roadmap, int type, const Fleet& fleet,
                                    graph::EdgeValidator* validator = nullptr, const core::StopCondition& stop = {});

// Per vertex, whether it can drive over the type's usable motion edges to
// one of `poses` (interaction vertices of the type) of a placement not its
// own, checking edges as reached_by_robots does.
std::vector<char> leaving_for_another_placement(graph::Roadmap& roadmap, int type,
                                                const std::vector<graph::VertexId>& poses,
                                                graph::EdgeValidator* validator = nullptr,
                                                const core::StopCondition& stop = {});

// A car type's interaction vertices its robots cannot drive to (`to`) and,
// for a car that cannot reverse, those they reach but cannot drive from to
// the hand-off pose of another placement they reach (`from`), in id order.
struct UnjoinedPoses {
  std::vector<graph::VertexId> to, from;
};

// Per agent type: empty for a type without a turning radius or without robots.
std::vector<UnjoinedPoses> unjoined_interaction_vertices(graph::Roadmap& roadmap,
                                                         const std::vector<geometry::AgentType>& types,
                                                         const Fleet& fleet, graph::EdgeValidator* validator = nullptr,
                                                         const core::StopCondition& stop = {});

// What the lattice searches of one type found, by placement.
struct LatticeVerdicts {
  std::set<int> joined;     // a way was found and added
  std::set<int> none;       // every search proved there is none on the lattice
  std::set<int> exhausted;  // a search ran out of states first: nothing proven
};

struct LatticeReport {
  double spacing = 0.0;
  int headings = 0;
  long states = 0;  // expanded, all searches
  LatticeVerdicts to, from;
};

class LatticeJoins {
 public:
  // For each unjoined interaction vertex of a car type (every motion its
  // robots could drive checked first) not searched for before: a way to it
  // from a robot of its type or a hand-off pose one reaches, searched
  // backward from it; for a car that cannot reverse, where it has none on,
  // a way from it to the hand-off pose of another placement they reach.
  // Adds the ways found; returns whether it searched and whether it added any. `spaces`: one per type,
  // the same at every call; `resolution` as FreeSpace::is_motion_valid's.
  // Throws core::Stopped when `stop` expires.
  struct Outcome {
    bool searched = false;
    bool added = false;
    long states = 0;  // expanded
  };
  Outcome join(graph::Roadmap& roadmap, const std::vector<geometry::FreeSpace>& spaces, graph::EdgeValidator& validator,
               double resolution, const Fleet& fleet, const core::StopCondition& stop = {});

  // The type's searches so far; null when none ran.
  const LatticeReport* report(int type) const;
  // Every vertex searched from counts as new again (the roadmap was rewound).
  void clear();

 private:
  const graph::Lattice& lattice(const geometry::FreeSpace& space, int type, double resolution);

  std::map<int, std::unique_ptr<graph::Lattice>> lattices_;  // built when first searched
  std::map<int, LatticeReport> reports_;
  std::set<std::pair<graph::VertexId, bool>> searched_;  // (vertex, a way to it)
};

}  // namespace itplan::search
