// A state lattice for a car type (Pivtoraiko, Knepper and Kelly 2009): poses
// on a square grid of `spacing` metres with `headings` evenly spaced
// headings, joined by motion primitives, the type's own shortest curves
// (Dubins or Reeds-Shepp) from a lattice pose to every lattice pose within
// reach, less those that pass through another lattice pose at no extra time.
// A sampled roadmap may miss a way a car has (joins that need room to turn);
// a search of the lattice is complete over it: when it expands every state it
// can reach without meeting the goal, no way exists whose poses lie on the
// lattice. Used where a car's sampled layer leaves hand-off poses unjoined.
// Not in the paper: its roadmaps are sampled only.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/FreeSpace.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace itplan::graph {

struct LatticeSettings {
  double spacing = 0.0;      // metres between grid points; 0: half the turning radius
  int headings = 16;         // evenly spaced, the first along +x
  double reach = 0.0;        // longest primitive, metres of curve; 0: 2 turning radii (1.5 reversing)
  long max_states = 400000;  // states a search expands before it gives up
};

// A primitive from a lattice pose of heading `from` to the pose (di, dj)
// grid steps away with heading `to`; its time is the type's motion duration.
struct LatticePrimitive {
  int di = 0, dj = 0;
  int to = 0;
  double duration = 0.0;
};

enum class LatticeOutcome {
  found,     // a way, in `poses`
  none,      // every state reachable from the start was expanded: no way on the lattice
  exhausted  // max_states or the stop condition ran out first: nothing proven
};

struct LatticeWay {
  LatticeOutcome outcome = LatticeOutcome::none;
  // In driving order, each joined to the next by the type's motion, valid.
  std::vector<geometry::Pose2> poses;
  std::size_t end = 0;  // which of the targets (or sources, searched backward) it joins
  long states = 0;      // expanded
};

class Lattice {
 public:
  // For the type of `space`, which must have a turning radius; `resolution`
  // is FreeSpace::is_motion_valid's. The grid's origin is the world bounds'
  // lower left corner.
  Lattice(const geometry::FreeSpace& space, double resolution, LatticeSettings settings = {});

  double spacing() const { return settings_.spacing; }
  int headings() const { return settings_.headings; }
  double reach() const { return settings_.reach; }
  const std::vector<LatticePrimitive>& primitives(int heading) const { return out_[static_cast<std::size_t>(heading)]; }
  std::size_t num_primitives() const;

  // The quickest way over the lattice the type drives from `from` to one of
  // `to`: from `from` onto a lattice pose, along primitives, off to the
  // target, each leg at most `reach` long. `to` empty: none.
  LatticeWay way_from(const geometry::Pose2& from, std::span<const geometry::Pose2> to,
                      const core::StopCondition& stop = {}) const;
  // The quickest from one of `from` to `to`, searched backward from `to`, so
  // that proving there is none expands only what can reach `to`.
  LatticeWay way_to(std::span<const geometry::Pose2> from, const geometry::Pose2& to,
                    const core::StopCondition& stop = {}) const;

 private:
  struct Search;
  LatticeWay search(const geometry::Pose2& origin, std::span<const geometry::Pose2> ends, bool forward,
                    const core::StopCondition& stop) const;

  geometry::FreeSpace space_;
  double resolution_;
  LatticeSettings settings_;
  std::vector<std::vector<LatticePrimitive>> out_;  // per heading, the primitives leaving it
  std::vector<std::vector<LatticePrimitive>> in_;   // per heading, those arriving (di, dj back to the start)
};

}  // namespace itplan::graph
