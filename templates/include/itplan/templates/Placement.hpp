// Where a template is tiled into the world (Section IV-B): a pose mapping the
// template frame into the world, or a request for automatic placement along the
// boundary between two terrain kinds.
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <array>
#include <optional>
#include <string>

namespace itplan::templates {

struct AutoPlacement {
  long count = 1;
  std::array<std::string, 2> between;  // from this kind into that one
};

struct Placement {
  std::string template_name;
  std::optional<geometry::Pose2> pose;     // set for a placement given by hand
  std::optional<AutoPlacement> automatic;  // set for `auto:`; exactly one of the two
};

}  // namespace itplan::templates
