// Candidate placements along shorelines: stations a short arc apart, each the
// template frame at the shore point (x axis from the first kind into the
// second), valid when every participant's way in the built template, from its
// start to its interaction pose, stays valid in the world.
// Not in the paper (its future work: automatic placement).
#pragma once

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/placement/Shoreline.hpp>
#include <itplan/templates/TemplateBuilder.hpp>

#include <vector>

namespace itplan::placement {

// Each participant's way from its start to its interaction pose, in the template frame.
struct TemplateWays {
  std::vector<int> types;                               // per participant
  std::vector<std::vector<geometry::Pose2>> ways;       // per participant, start first, interaction pose last
  std::vector<templates::ParticipantRoadmap> roadmaps;  // per participant: what the thorough check searches
};
TemplateWays template_ways(const templates::BuiltTemplate& built);

// Whether the template fits with its frame at `frame`: each participant's way
// stays valid in the world. `thorough`: where that way does not, whether any
// path of the participant's template roadmap from its start to its
// interaction pose does (as the planner, validating a tiled copy lazily, sees it).
bool template_fits(const TemplateWays& ways, const geometry::Pose2& frame,
                   const std::vector<geometry::FreeSpace>& spaces, double resolution, bool thorough = false);

// Positions along several shorelines as one coordinate: [0, total length).
class ShoreCoordinate {
 public:
  explicit ShoreCoordinate(std::vector<Shoreline> lines);
  double length() const { return starts_.empty() ? 0.0 : starts_.back() + lines_.back().length(); }
  ShorePoint at(double u) const;
  const std::vector<Shoreline>& lines() const { return lines_; }

 private:
  std::vector<Shoreline> lines_;
  std::vector<double> starts_;  // of each line along the coordinate
};

struct Station {
  double u = 0.0;  // along the coordinate
  geometry::Pose2 frame;
  bool valid = false;
  bool corner = false;  // where the shore turns; its frame faces along the bisector (slid along it to fit)
};

// Stations `spacing` apart along every line (each line's ends included).
std::vector<Station> stations_along(const ShoreCoordinate& shore, double spacing, const TemplateWays& ways,
                                    const std::vector<geometry::FreeSpace>& spaces, double resolution);

}  // namespace itplan::placement
