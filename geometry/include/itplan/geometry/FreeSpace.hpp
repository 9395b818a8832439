// One agent type's free space in one world, computed once (CGAL Boolean set
// operations on an exact kernel), and the one definition of pose and motion
// validity (docs/formats.md section 1) that every module and test uses.
// Paper: Sections III and IV-C (C_free of each agent type, where its roadmap lives).
#pragma once

#include <itplan/Error.hpp>
#include <itplan/core/Rng.hpp>
#include <itplan/geometry/AgentType.hpp>
#include <itplan/geometry/World.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace itplan::geometry {

// Contacts closer than this count as touching. A footprint may touch the edge of
// its terrain or the bounds (it still lies on them) but must stay farther than
// this from every obstacle.
inline constexpr double kContactTolerance = 1e-9;

struct FreeRegion {
  Polygon outer;               // counter-clockwise
  std::vector<Polygon> holes;  // clockwise
};

class FreeSpace {
 public:
  // Throws InputError for a world or type that scenario::check_scenario
  // would reject (polygons that are not simple, empty bounds, ...).
  FreeSpace(const World& world, const AgentType& type);

  const AgentType& agent_type() const;
  const World& world() const;

  // Area in square metres where the type's terrain lies inside the bounds and
  // outside every obstacle (footprint size not taken off).
  double area() const;
  const std::vector<FreeRegion>& regions() const;

  // The footprint lies inside the bounds, entirely on terrain the type lists,
  // and touches no obstacle.
  bool is_valid(const Pose2& pose) const;

  // Every pose along the motion is valid. Checked at steps of at most
  // `resolution` metres of footprint travel (see motion_steps), each checked
  // pose grown by half the travel between steps, so that the poses between
  // are covered too: conservative by at most `resolution` of clearance.
  // A motion whose whole sweep (the box its ends span, grown by the
  // footprint's bounding radius) lies in cells no boundary crosses is valid
  // without stepping: in open parts of a world most are. A disc's motion is
  // checked exactly, without steps: it sweeps a capsule.
  // For a type with a turning radius the motion is its curve
  // (Motion.hpp), checked piece by piece: lines as above, arcs the same way
  // with the travel a footprint point makes along them.
  bool is_motion_valid(const Pose2& from, const Pose2& to, double resolution) const;

  // Why a pose is invalid, in words ("touches obstacle 2"); empty when valid.
  std::string explain(const Pose2& pose) const;

  // A point uniformly distributed over the free regions (by area).
  // Returns nothing when the type has no free area.
  std::optional<Point2> sample_point(core::Rng& rng) const;

  // A candidate pose, not checked: a uniform point of the free regions with a
  // uniform heading (four draws of rng). Nothing when there is no free area.
  std::optional<Pose2> sample_pose(core::Rng& rng) const;

  // A valid pose: a uniform point of the free regions with a uniform heading,
  // redrawn until valid. Sampling inside the free regions keeps this efficient
  // when they are a small part of the bounds. Nothing after `max_attempts`.
  std::optional<Pose2> sample_valid_pose(core::Rng& rng, int max_attempts = 1000) const;

 private:
  struct Impl;
  // Immutable once built, so copies share it: a FreeSpace is a value that
  // costs a pointer to copy, and every thread may read it at once.
  std::shared_ptr<const Impl> impl_;
};

}  // namespace itplan::geometry
