// Travel times between points of interest (task points, the participants'
// interaction poses at every candidate station) on each agent type's roadmap,
// built once without templates and checked up front, so that evaluating a
// placement afterwards is table look-ups: microseconds, not a planning run.
// Not in the paper (automatic placement is its future work).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace itplan::placement {

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

class TravelTimes {
 public:
  // Builds each type's roadmap (the scenario's PRM settings, its robots'
  // starts included) and checks every edge. Throws core::Stopped.
  TravelTimes(const scenario::Scenario& scenario, const std::vector<geometry::FreeSpace>& spaces, std::uint64_t seed,
              const core::StopCondition& stop = {});
  ~TravelTimes();
  TravelTimes(TravelTimes&&) noexcept;

  // A pose of a type, joined by a valid motion to a nearby roadmap vertex in a
  // part of the roadmap one of its robots can reach; -1 when it cannot be.
  int add_pose(int type, const geometry::Pose2& pose);
  // An interaction pose reached along a template's way (`way.back()` is the
  // pose): joined where along the way it is quickest, as a tiled template's
  // roadmap lets the robot come in along it. -1 when no pose of it can be.
  int add_way(int type, const std::vector<geometry::Pose2>& way);
  // Computes the times between every two points added (same type). Throws core::Stopped.
  void compute(const core::StopCondition& stop = {});
  // Seconds from a to b (points of the same type); kUnreachable otherwise, or for -1.
  double time(int a, int b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace itplan::placement
