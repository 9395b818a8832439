#include "RosMessages.hpp"

#include "Cdr.hpp"

#include <bit>
#include <cmath>

namespace itplan::exports::ros {
namespace {

static_assert(std::endian::native == std::endian::little, "CDR is written little endian as the machine holds it");

const std::string kRule = "================================================================================\n";

// Each definition a message uses, as rosbag2 appends them.
std::string with(std::string text, std::initializer_list<const char*> used) {
  for (const char* name : used) {
    text += kRule + "MSG: " + name + "\n";
    const std::string n = name;
    if (n == "std_msgs/Header") text += "builtin_interfaces/Time stamp\nstring frame_id\n";
    if (n == "builtin_interfaces/Time" || n == "builtin_interfaces/Duration") text += "int32 sec\nuint32 nanosec\n";
    if (n == "geometry_msgs/Point" || n == "geometry_msgs/Vector3") text += "float64 x\nfloat64 y\nfloat64 z\n";
    if (n == "geometry_msgs/Quaternion") text += "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n";
    if (n == "geometry_msgs/Pose") text += "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n";
    if (n == "geometry_msgs/PoseStamped") text += "std_msgs/Header header\ngeometry_msgs/Pose pose\n";
    if (n == "geometry_msgs/Transform")
      text += "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n";
    if (n == "geometry_msgs/TransformStamped")
      text += "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n";
    if (n == "std_msgs/ColorRGBA") text += "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n";
    if (n == "visualization_msgs/Marker")
      text +=
          "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\n"
          "geometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\n"
          "bool frame_locked\ngeometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring texture_resource\n"
          "sensor_msgs/CompressedImage texture\nvisualization_msgs/UVCoordinate[] uv_coordinates\nstring text\n"
          "string mesh_resource\nvisualization_msgs/MeshFile mesh_file\nbool mesh_use_embedded_materials\n";
    if (n == "sensor_msgs/CompressedImage") text += "std_msgs/Header header\nstring format\nuint8[] data\n";
    if (n == "visualization_msgs/UVCoordinate") text += "float32 u\nfloat32 v\n";
    if (n == "visualization_msgs/MeshFile") text += "string filename\nuint8[] data\n";
  }
  return text;
}

void time(cdr::Writer& w, double t) {
  const double sec = std::floor(t);
  auto nanosec = static_cast<std::uint32_t>(std::llround((t - sec) * 1e9));
  auto whole = static_cast<std::int32_t>(sec);
  if (nanosec >= 1000000000u) nanosec -= 1000000000u, ++whole;
  w.i32(whole);
  w.u32(nanosec);
}

void header(cdr::Writer& w, const std::string& frame, double t) {
  time(w, t);
  w.string(frame);
}

// A heading about z as a quaternion.
void orientation(cdr::Writer& w, double theta) {
  w.f64(0.0);
  w.f64(0.0);
  w.f64(std::sin(theta / 2));
  w.f64(std::cos(theta / 2));
}

void pose(cdr::Writer& w, const geometry::Pose2& p, double z = 0.0) {
  w.f64(p.x);
  w.f64(p.y);
  w.f64(z);
  orientation(w, p.theta);
}

void pose_stamped(cdr::Writer& w, const std::string& frame, const PoseAt& p) {
  header(w, frame, p.t);
  pose(w, p.pose);
}

void marker(cdr::Writer& w, const std::string& frame, double t, const Marker& m) {
  header(w, frame, t);
  w.string(m.ns);
  w.i32(m.id);
  w.i32(m.type);
  w.i32(0);  // ADD
  pose(w, m.pose, m.z);
  w.f64(m.scale_x);
  w.f64(m.scale_y);
  w.f64(m.scale_z);
  for (const float c : {m.color.r, m.color.g, m.color.b, m.color.a}) w.f32(c);
  time(w, 0.0);  // lifetime: forever
  w.boolean(false);
  w.sequence_size(m.points.size());
  for (const auto& p : m.points) {
    w.f64(p.x());
    w.f64(p.y());
    w.f64(m.z);
  }
  w.sequence_size(0);  // colors
  w.string("");        // texture_resource
  header(w, "", 0.0);  // texture: an empty sensor_msgs/CompressedImage
  w.string("");
  w.sequence_size(0);
  w.sequence_size(0);  // uv_coordinates
  w.string(m.text);
  w.string("");  // mesh_resource
  w.string("");  // mesh_file
  w.sequence_size(0);
  w.boolean(false);
}

}  // namespace

const Schema& path_schema() {
  static const Schema s{"nav_msgs/msg/Path",
                        with("std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n",
                             {"std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/PoseStamped",
                              "geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion"})};
  return s;
}

const Schema& pose_stamped_schema() {
  static const Schema s{"geometry_msgs/msg/PoseStamped",
                        with("std_msgs/Header header\ngeometry_msgs/Pose pose\n",
                             {"std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Pose", "geometry_msgs/Point",
                              "geometry_msgs/Quaternion"})};
  return s;
}

const Schema& tf_schema() {
  static const Schema s{"tf2_msgs/msg/TFMessage",
                        with("geometry_msgs/TransformStamped[] transforms\n",
                             {"geometry_msgs/TransformStamped", "std_msgs/Header", "builtin_interfaces/Time",
                              "geometry_msgs/Transform", "geometry_msgs/Vector3", "geometry_msgs/Quaternion"})};
  return s;
}

const Schema& marker_array_schema() {
  static const Schema s{
      "visualization_msgs/msg/MarkerArray",
      with("visualization_msgs/Marker[] markers\n",
           {"visualization_msgs/Marker", "std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Pose",
            "geometry_msgs/Point", "geometry_msgs/Quaternion", "geometry_msgs/Vector3", "std_msgs/ColorRGBA",
            "builtin_interfaces/Duration", "sensor_msgs/CompressedImage", "visualization_msgs/UVCoordinate",
            "visualization_msgs/MeshFile"})};
  return s;
}

std::string path_cdr(const std::string& frame, double t, const std::vector<PoseAt>& poses) {
  cdr::Writer w;
  header(w, frame, t);
  w.sequence_size(poses.size());
  for (const auto& p : poses) pose_stamped(w, frame, p);
  return w.bytes();
}

std::string pose_stamped_cdr(const std::string& frame, const PoseAt& p) {
  cdr::Writer w;
  pose_stamped(w, frame, p);
  return w.bytes();
}

std::string tf_cdr(const std::string& frame, double t, const std::vector<Transform>& transforms) {
  cdr::Writer w;
  w.sequence_size(transforms.size());
  for (const auto& tr : transforms) {
    header(w, frame, t);
    w.string(tr.child);
    w.f64(tr.pose.x);
    w.f64(tr.pose.y);
    w.f64(0.0);
    orientation(w, tr.pose.theta);
  }
  return w.bytes();
}

std::string marker_array_cdr(const std::string& frame, double t, const std::vector<Marker>& markers) {
  cdr::Writer w;
  w.sequence_size(markers.size());
  for (const auto& m : markers) marker(w, frame, t, m);
  return w.bytes();
}

}  // namespace itplan::exports::ros
