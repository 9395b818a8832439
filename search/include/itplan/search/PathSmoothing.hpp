// Shorter, smoother subtask paths after the search, in the spirit
// of OMPL's PathSimplifier (Sucan, Moll and Kavraki 2012): a greedy pass
// that drops every vertex it can, random shortcuts between points along the
// path, and a pass over the headings of the poses between (turns spread over
// a holonomic robot's moves; tangent headings for a car, whose curves the
// shortcuts then follow). Every change is checked by the one validity check
// (geometry::FreeSpace) and kept only where it makes the path quicker, so the
// result is never slower than the roadmap's path. The ends stay, and so do
// the templates' approach motions: the motion out of the interaction pose a
// subtask starts at and the one into the pose it hands over at. Seeded: the
// same inputs give the same paths.
// Not in the paper: what a robot would drive of the roadmap's path.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/AgentType.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/graph/Roadmap.hpp>
#include <itplan/search/Subtask.hpp>

#include <cstdint>
#include <vector>

namespace itplan::search {

struct SmoothingStats {
  long paths = 0;
  long checks = 0;      // motions checked
  long improved = 0;    // changes kept
  double before = 0.0;  // the subtasks' durations as searched
  double after = 0.0;   // ... and as smoothed
  SmoothingStats& operator+=(const SmoothingStats& o) {
    paths += o.paths, checks += o.checks, improved += o.improved, before += o.before, after += o.after;
    return *this;
  }
};

// One path smoothed for the space's type: its first `fixed_front` and last
// `fixed_back` poses (at least one each) are kept as they are.
std::vector<geometry::Pose2> smooth_path(const std::vector<geometry::Pose2>& path, std::size_t fixed_front,
                                         std::size_t fixed_back, const geometry::FreeSpace& space, double resolution,
                                         std::uint64_t seed, SmoothingStats& stats,
                                         const core::StopCondition& stop = {});

// Smooths each subtask's path: its `vertices` become the smoothed path's
// poses (new ones added to the roadmap as vertices of the layer, without
// edges: only the schedule's carry follows them), its `duration` their
// motions' durations, and its `path` the poses a plan writes (for a type
// with a turning radius, the curves' samples: geometry::motion_samples).
// Not smoothing is write_subtask_paths alone.
void smooth_subtasks(graph::Roadmap& roadmap, std::vector<Subtask>& subtasks,
                     const std::vector<geometry::FreeSpace>& spaces, double resolution, std::uint64_t seed,
                     SmoothingStats& stats, const core::StopCondition& stop = {});

// Sets each subtask's `path` to the poses a plan writes for its `vertices`
// as they are: the vertices' poses, or for a type with a turning radius the
// curves' samples between them.
void write_subtask_paths(const graph::Roadmap& roadmap, std::vector<Subtask>& subtasks,
                         const std::vector<geometry::FreeSpace>& spaces, double resolution);

}  // namespace itplan::search
