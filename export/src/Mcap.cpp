#include "McapWriter.hpp"
#include "RosMessages.hpp"

#include <itplan/export/Mcap.hpp>
#include <itplan/io/Palette.hpp>
#include <itplan/schedule/PlanFacts.hpp>
#include <itplan/schedule/Trajectory.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

namespace itplan::exports {
namespace {

const std::string kFrame = "map";

std::uint64_t nanoseconds(double t) { return static_cast<std::uint64_t>(std::llround(std::max(t, 0.0) * 1e9)); }

ros::Rgba rgba(unsigned hex) {
  return {((hex >> 16) & 0xFF) / 255.0f, ((hex >> 8) & 0xFF) / 255.0f, (hex & 0xFF) / 255.0f, 1.0f};
}

// The pictures' colours (io/Palette.hpp): a lake is as blue as in plan.svg.
ros::Rgba task_colour(std::size_t k) { return rgba(io::task_hex(k)); }
ros::Rgba kind_colour(const geometry::World& world, const std::string& kind) {
  return rgba(io::terrain_hex(world, kind));
}

ros::Marker outline(const std::string& ns, int id, const geometry::Polygon& polygon, ros::Rgba colour, double width) {
  ros::Marker m;
  m.ns = ns;
  m.id = id;
  m.type = 4;  // LINE_STRIP
  m.scale_x = width;
  m.color = colour;
  m.points.assign(polygon.begin(), polygon.end());
  if (!polygon.empty()) m.points.push_back(polygon.front());  // closed
  return m;
}

// Terrain outlines, obstacles and the placements' frames.
std::vector<ros::Marker> world_markers(const scenario::Scenario& s, const io::PlanRecord& plan) {
  const auto& b = s.world.bounds;
  const double width = std::max(b.width(), b.height()) / 500;
  std::vector<ros::Marker> out;
  out.push_back(outline("bounds", 0, {{b.xmin, b.ymin}, {b.xmax, b.ymin}, {b.xmax, b.ymax}, {b.xmin, b.ymax}},
                        kind_colour(s.world, s.world.default_terrain), width));
  for (std::size_t i = 0; i < s.world.terrain.size(); ++i)
    out.push_back(outline("terrain", static_cast<int>(i), s.world.terrain[i].polygon,
                          kind_colour(s.world, s.world.terrain[i].kind), width));
  for (std::size_t i = 0; i < s.world.obstacles.size(); ++i)
    out.push_back(
        outline("obstacles", static_cast<int>(i), s.world.obstacles[i].polygon, {0.3f, 0.3f, 0.3f, 1.0f}, width));
  for (std::size_t i = 0; i < plan.placements.size(); ++i) {
    ros::Marker m;
    m.ns = "placements";
    m.id = static_cast<int>(i);
    m.type = 0;  // ARROW along the template frame's x axis
    m.pose = plan.placements[i].pose;
    m.scale_x = 20 * width, m.scale_y = 4 * width, m.scale_z = 4 * width;
    m.color = {1.0f, 0.69f, 0.0f, 1.0f};
    out.push_back(std::move(m));
  }
  return out;
}

// Each payload at time t, where schedule::payload_position says (as the
// viewer shows it): at its start before the pickup, with its holder, midway
// between the two robots during a hand-off, where it was put down after.
class Payloads {
 public:
  Payloads(const io::PlanRecord& plan, const schedule::Schedule& schedule) : schedule_(schedule) {
    for (const auto& s : plan.subtasks) {
      if (s.index != 0 || s.path.empty()) continue;
      const auto at = std::find(plan.tasks.begin(), plan.tasks.end(), s.task);
      tasks_.push_back({s.task, static_cast<int>(at - plan.tasks.begin()), s.path.front().position()});
    }
  }

  std::vector<ros::Marker> at(double t) const {
    std::vector<ros::Marker> out;
    for (const Task& task : tasks_) {
      const geometry::Point2 p = schedule::payload_position(schedule_, task.index, t, task.start);
      ros::Marker m;
      m.ns = "payloads";
      m.id = task.index;
      m.type = 2;  // SPHERE
      m.pose = {p.x(), p.y(), 0.0};
      m.z = 1.0;
      m.scale_x = m.scale_y = m.scale_z = 1.5;
      m.color = task_colour(static_cast<std::size_t>(task.index));  // as the pictures colour task `index`
      m.text = task.name;
      out.push_back(std::move(m));
    }
    return out;
  }

 private:
  struct Task {
    std::string name;
    int index = -1;  // into the plan's tasks
    geometry::Point2 start;
  };
  const schedule::Schedule& schedule_;
  std::vector<Task> tasks_;  // those with subtasks, in the plan's order
};

}  // namespace

std::string ros_name(const std::string& name) {
  std::string out;
  for (const char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out.front()))) out.insert(out.begin(), '_');
  return out;
}

McapSummary write_plan_mcap(std::ostream& out, const scenario::Scenario& scenario, const io::PlanRecord& plan,
                            double rate, const std::string& library) {
  mcap::Writer w(out, "ros2", library);
  const auto schema = [&](const ros::Schema& s) { return w.add_schema(s.name, "ros2msg", s.text); };
  const std::uint16_t path_schema = schema(ros::path_schema()), pose_schema = schema(ros::pose_stamped_schema()),
                      tf_schema = schema(ros::tf_schema()), marker_schema = schema(ros::marker_array_schema());
  const std::uint16_t world = w.add_channel(marker_schema, "/world", "cdr");
  const std::uint16_t payloads = w.add_channel(marker_schema, "/payloads", "cdr");
  const std::uint16_t tf = w.add_channel(tf_schema, "/tf", "cdr");
  std::vector<std::uint16_t> plan_channel, pose_channel;
  for (const auto& r : plan.robots) {
    const std::string name = ros_name(r.name);
    plan_channel.push_back(w.add_channel(path_schema, "/" + name + "/plan", "cdr"));
    pose_channel.push_back(w.add_channel(pose_schema, "/" + name + "/pose", "cdr"));
  }
  const schedule::Schedule schedule = io::schedule_of(plan);  // robots in the record's order

  w.message(world, 0, ros::marker_array_cdr(kFrame, 0.0, world_markers(scenario, plan)));
  for (std::size_t i = 0; i < plan.robots.size(); ++i) {
    std::vector<ros::PoseAt> poses;
    for (const auto& s : plan.robots[i].trajectory) poses.push_back({s.t, s.pose});
    w.message(plan_channel[i], 0, ros::path_cdr(kFrame, 0.0, poses));
  }

  // Samples at k / rate and at the schedule's end; the payloads at each
  // event, merged in time order.
  const Payloads where(plan, schedule);
  const std::vector<double> times = schedule::sample_times(plan.horizon, 1.0 / rate);
  std::size_t next_event = 0;
  const auto payloads_until = [&](double t) {
    for (; next_event < plan.events.size() && plan.events[next_event].time <= t; ++next_event) {
      const double at = plan.events[next_event].time;
      if (next_event + 1 < plan.events.size() && plan.events[next_event + 1].time == at) continue;  // once a time
      w.message(payloads, nanoseconds(at), ros::marker_array_cdr(kFrame, at, where.at(at)));
    }
  };
  for (const double t : times) {
    payloads_until(t - 1e-12);
    std::vector<ros::Transform> transforms;
    for (std::size_t i = 0; i < plan.robots.size(); ++i) {
      if (schedule.robots[i].empty()) continue;
      const geometry::Pose2 pose = schedule.robots[i].at(t);
      w.message(pose_channel[i], nanoseconds(t), ros::pose_stamped_cdr(kFrame, {t, pose}));
      transforms.push_back({ros_name(plan.robots[i].name), pose});
    }
    w.message(tf, nanoseconds(t), ros::tf_cdr(kFrame, t, transforms));
  }
  payloads_until(plan.horizon + 1.0);
  w.finish();
  return {w.messages(), w.bytes_written()};
}

}  // namespace itplan::exports
