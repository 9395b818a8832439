// The ROS 2 messages the MCAP export writes (nav_msgs/Path,
// geometry_msgs/PoseStamped, tf2_msgs/TFMessage,
// visualization_msgs/MarkerArray as of Humble and later), each as its
// ros2msg schema text (with the definitions it uses) and its CDR encoding.
// Internal to export.
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <string>
#include <vector>

namespace itplan::exports::ros {

struct Stamp {
  double t = 0.0;  // seconds from the epoch
};

struct PoseAt {
  double t = 0.0;
  geometry::Pose2 pose;
};

struct Transform {
  std::string child;  // frame of the robot
  geometry::Pose2 pose;
};

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

// A marker of the world or a payload (visualization_msgs/msg/Marker).
struct Marker {
  std::string ns;
  int id = 0;
  int type = 0;  // ARROW 0, CUBE 1, SPHERE 2, LINE_STRIP 4, TEXT_VIEW_FACING 9
  geometry::Pose2 pose;
  double z = 0.0;
  double scale_x = 1, scale_y = 1, scale_z = 1;
  Rgba color;
  std::vector<geometry::Point2> points;  // LINE_STRIP
  std::string text;
};

struct Schema {
  std::string name;  // e.g. "nav_msgs/msg/Path"
  std::string text;  // ros2msg: its fields, then each definition it uses
};
const Schema& path_schema();
const Schema& pose_stamped_schema();
const Schema& tf_schema();
const Schema& marker_array_schema();

std::string path_cdr(const std::string& frame, double t, const std::vector<PoseAt>& poses);
std::string pose_stamped_cdr(const std::string& frame, const PoseAt& pose);
std::string tf_cdr(const std::string& frame, double t, const std::vector<Transform>& transforms);
std::string marker_array_cdr(const std::string& frame, double t, const std::vector<Marker>& markers);

}  // namespace itplan::exports::ros
