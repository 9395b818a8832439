// A plan as a ROS 2 bag in MCAP (docs/formats.md section 10): CDR messages
// with ros2msg schemas, so that `ros2 bag play` and Foxglove read it. Per
// robot /<robot>/plan (nav_msgs/Path, once at t = 0) and /<robot>/pose
// (geometry_msgs/PoseStamped at `rate` Hz over the schedule); /tf
// (tf2_msgs/TFMessage, map -> each robot, at the same times); /world
// (visualization_msgs/MarkerArray: terrain, obstacles, placements, once)
// and /payloads (a marker per payload, at each event). Times are the
// schedule's seconds from the Unix epoch (t = 0 is 1970-01-01T00:00:00Z).
#pragma once

#include <itplan/io/PlanRecord.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <cstdint>
#include <ostream>
#include <string>

namespace itplan::exports {

struct McapSummary {
  std::uint64_t messages = 0, bytes = 0;
};

// A robot's name as a ROS 2 name: letters, digits and '_' (others become
// '_'), not starting with a digit (then '_' first); its topics are /NAME/...
// and its tf frame NAME.
std::string ros_name(const std::string& name);

// Writes the bag to `out` as it goes; `rate` in samples a second (> 0).
McapSummary write_plan_mcap(std::ostream& out, const scenario::Scenario& scenario, const io::PlanRecord& plan,
                            double rate, const std::string& library);

}  // namespace itplan::exports
