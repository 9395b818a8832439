// A payload to move and the robots that may move it (Section III).
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <string>

namespace itplan::scenario {

struct Task {
  std::string name;
  geometry::Point2 start = geometry::Point2::Zero();
  geometry::Point2 goal = geometry::Point2::Zero();
  double radius = 1.0;   // how close (x, y) of the carrying robot must come
  double release = 0.0;  // seconds: the payload exists from then on; no pickup before
};

struct Robot {
  std::string name;
  std::string type;  // agent type name
  geometry::Pose2 start;
};

}  // namespace itplan::scenario
