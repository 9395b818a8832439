// The independent checker's half for `schedule`: it re-derives from
// the scenario and plan.json alone that every robot starts at its start at
// t = 0, drives no faster than its speeds on valid poses, never overlaps
// another robot (Boost.Geometry polygons at fine time steps, not the
// planner's distance code), and that the events carry each payload from
// pickup (not before its release) to dropoff with exactly one robot at a
// time, along the subtasks.
#include "support/CheckerSteps.hpp"
#include "support/PlanChecker.hpp"

#include <itplan/geometry/Footprint.hpp>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>

namespace itplan::test {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;

struct TimedPoseJ {
  double t;
  geometry::Pose2 pose;
};

// pose_at for times that only grow: `cursor` (from 1) remembers where the last one was.
geometry::Pose2 pose_from(const std::vector<TimedPoseJ>& tr, double t, std::size_t& cursor) {
  if (t <= tr.front().t) return tr.front().pose;
  if (t >= tr.back().t) return tr.back().pose;
  while (tr[cursor].t < t) ++cursor;
  const auto& a = tr[cursor - 1];
  const auto& b = tr[cursor];
  const double s = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  return {a.pose.x + s * (b.pose.x - a.pose.x), a.pose.y + s * (b.pose.y - a.pose.y),
          a.pose.theta + s * geometry::angle_difference(a.pose.theta, b.pose.theta)};
}

geometry::Pose2 pose_at(const std::vector<TimedPoseJ>& tr, double t) {
  std::size_t cursor = 1;
  return pose_from(tr, t, cursor);
}

// Whether p is a pose of the straight motion from a to b (geometry::interpolate).
bool on_motion(const geometry::Pose2& a, const geometry::Pose2& b, const geometry::Pose2& p) {
  const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
  const double turn = geometry::angle_difference(a.theta, b.theta);
  double s = 0.0;
  if (length2 > 1e-12)
    s = ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2;
  else if (std::abs(turn) > 1e-12)
    s = geometry::angle_difference(a.theta, p.theta) / turn;
  if (s < -1e-9 || s > 1 + 1e-9) return false;
  return same_pose(p, {a.x + s * dx, a.y + s * dy, a.theta + s * turn});
}

// The footprint as a Boost.Geometry polygon; circles as a circumscribed 48-gon.
BgPolygon outline(const geometry::Footprint& f, const geometry::Pose2& pose) {
  std::vector<geometry::Point2> local;
  if (const auto* b = std::get_if<geometry::BoxFootprint>(&f)) {
    const double hl = b->length / 2, hw = b->width / 2;
    local = {{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}};
  } else if (const auto* c = std::get_if<geometry::CircleFootprint>(&f)) {
    const double r = c->radius / std::cos(std::numbers::pi / 48);
    for (int i = 0; i < 48; ++i)
      local.push_back({r * std::cos(i * std::numbers::pi / 24), r * std::sin(i * std::numbers::pi / 24)});
  } else {
    local = std::get<geometry::PolygonFootprint>(f).points;
  }
  BgPolygon poly;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const auto& p : local)
    bg::append(poly.outer(), BgPoint(pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y()));
  bg::correct(poly);
  return poly;
}

}  // namespace

void check_schedule(const scenario::Scenario& s, const std::vector<geometry::FreeSpace>& spaces,
                    const nlohmann::json& plan, CheckReport& report) {
  auto fail = [&](const std::string& what) { report.problems.push_back(what); };
  constexpr double eps = 1e-6;
  if (!plan.contains("schedule")) return fail("missing key schedule");
  const auto& sched = plan["schedule"];
  for (const char* key : {"makespan", "robots", "events"})
    if (!sched.contains(key)) return fail(std::string("missing schedule.") + key);

  // Trajectories: start, speeds, validity.
  std::map<std::string, std::vector<TimedPoseJ>> trajectories;
  std::map<std::string, int> type_of;
  for (const auto& r : sched["robots"]) {
    const std::string name = r.at("robot");
    const scenario::Robot* robot = nullptr;
    for (const auto& candidate : s.robots)
      if (candidate.name == name) robot = &candidate;
    if (!robot) {
      fail("schedule: unknown robot " + name);
      continue;
    }
    if (trajectories.count(name)) fail("schedule: robot " + name + " twice");
    int type = -1;
    for (std::size_t i = 0; i < s.agent_types.size(); ++i)
      if (s.agent_types[i].name == robot->type) type = static_cast<int>(i);
    type_of[name] = type;
    std::vector<TimedPoseJ> tr;
    for (const auto& p : r.at("trajectory")) tr.push_back({p.at(0), {p.at(1), p.at(2), p.at(3)}});
    if (tr.empty()) {
      fail("schedule: empty trajectory of " + name);
      continue;
    }
    if (std::abs(tr.front().t) > eps || !same_pose(tr.front().pose, robot->start))
      fail("schedule: " + name + " does not start at its start at t = 0");
    const auto& at = s.agent_types[type];
    for (std::size_t i = 1; i < tr.size(); ++i) {
      const auto& a = tr[i - 1];
      const auto& b = tr[i];
      const double dt = b.t - a.t;
      const std::string where = "schedule: " + name + " sample " + std::to_string(i);
      if (dt < -eps) fail(where + ": time runs backwards");
      const double distance = std::hypot(b.pose.x - a.pose.x, b.pose.y - a.pose.y);
      const double turn = std::abs(geometry::angle_difference(a.pose.theta, b.pose.theta));
      if (distance > at.speed * dt * (1 + 1e-6) + 1e-9) fail(where + ": faster than its speed");
      if (turn > at.angular_speed * dt * (1 + 1e-6) + 1e-9) fail(where + ": turns faster than its angular speed");
      if (const std::string why = car_step_problem(at, a.pose, b.pose); !why.empty()) fail(where + ": " + why);
      if (distance > 0 || turn > 0) {
        if (!spaces[type].is_motion_valid(a.pose, b.pose, s.planner.prm.resolution / 4))
          fail(where + ": invalid motion");
      } else if (!spaces[type].is_valid(b.pose)) {
        fail(where + ": invalid pose");
      }
    }
    trajectories[name] = std::move(tr);
  }
  // Robots left out never move: they stand at their starts.
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const auto& r = s.robots[i];
    if (trajectories.count(r.name)) continue;
    trajectories[r.name] = {{0.0, r.start}};
    for (std::size_t t = 0; t < s.agent_types.size(); ++t)
      if (s.agent_types[t].name == r.type) type_of[r.name] = static_cast<int>(t);
  }

  // No two footprints overlap, at steps of a quarter of the resolution's travel.
  double horizon = 0.0, fastest = 0.0;
  for (const auto& [name, tr] : trajectories) horizon = std::max(horizon, tr.back().t);
  for (const auto& at : s.agent_types)
    fastest = std::max(fastest, at.speed + at.angular_speed * geometry::bounding_radius(at.footprint));
  const double step = fastest > 0 ? s.planner.prm.resolution / 4 / fastest : 0.01;
  std::vector<std::string> names;
  for (const auto& [name, tr] : trajectories) names.push_back(name);
  // Looked up once, not by name at every step (a thousand robots' names at every step were most of the time).
  std::vector<const decltype(trajectories.begin()->second)*> walked;
  std::vector<const geometry::Footprint*> footprint;
  for (const auto& name : names) {
    walked.push_back(&trajectories[name]);
    footprint.push_back(&s.agent_types[type_of[name]].footprint);
  }
  // Pairs are tested only within a grid cell of the largest reach or the
  // next (many robots), and each trajectory is walked with a cursor.
  double reach = 0.0;
  for (const auto& at : s.agent_types) reach = std::max(reach, geometry::bounding_radius(at.footprint) * 1.05);
  const double cell = std::max(2.0 * reach, 1e-3);
  std::vector<std::size_t> cursor(names.size(), 1);
  std::vector<geometry::Pose2> poses(names.size());
  // (cell, robot), sorted by cell: the cells' robots found by bisection (a map of cells rebuilt at every step
  // was most of the time at a thousand robots).
  std::vector<std::pair<std::int64_t, std::size_t>> cells(names.size());
  const auto cell_key = [](long cx, long cy) {
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(cx) << 32) ^
                                     (static_cast<std::uint64_t>(cy) & 0xffffffffULL));
  };
  const auto cell_of = [&](double v) { return static_cast<long>(std::floor(v / cell)); };
  long overlaps = 0;
  for (double t = 0.0; t <= horizon + step && overlaps < 5; t += step) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      poses[i] = pose_from(*walked[i], t, cursor[i]);
      cells[i] = {cell_key(cell_of(poses[i].x), cell_of(poses[i].y)), i};
    }
    std::sort(cells.begin(), cells.end());
    for (std::size_t i = 0; i < names.size(); ++i)
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy) {
          const std::int64_t k = cell_key(cell_of(poses[i].x) + dx, cell_of(poses[i].y) + dy);
          auto it = std::lower_bound(cells.begin(), cells.end(), std::pair<std::int64_t, std::size_t>{k, 0});
          for (; it != cells.end() && it->first == k; ++it) {
            const std::size_t j = it->second;
            if (j <= i) continue;
            const auto& fa = *footprint[i];
            const auto& fb = *footprint[j];
            const geometry::Pose2& pa = poses[i];
            const geometry::Pose2& pb = poses[j];
            if (std::hypot(pa.x - pb.x, pa.y - pb.y) >
                geometry::bounding_radius(fa) * 1.05 + geometry::bounding_radius(fb) * 1.05)
              continue;
            if (bg::intersects(outline(fa, pa), outline(fb, pb))) {
              fail("schedule: " + names[std::min(i, j)] + " and " + names[std::max(i, j)] +
                   " overlap at t = " + std::to_string(t));
              ++overlaps;
            }
          }
        }
  }

  // Events: one chain per solved task, along its subtasks.
  double last_time = 0.0, makespan = 0.0;
  std::map<std::string, std::vector<nlohmann::json>> by_task;
  for (const auto& e : sched["events"]) {
    const double t = e.at("time");
    if (t < last_time - eps) fail("schedule: events out of time order");
    last_time = t;
    by_task[e.at("task")].push_back(e);
    if (e.at("event") == "dropoff") makespan = std::max(makespan, t);
  }
  if (std::abs(makespan - sched["makespan"].get<double>()) > eps) fail("schedule: makespan is not the last dropoff");
  for (const auto& task : plan["tasks"]) {
    const std::string name = task.at("task");
    const auto& subtasks = task.at("subtasks");
    const auto& events = by_task[name];
    if (task.at("status") != "solved") {
      if (!events.empty()) fail(name + ": events for an unsolved task");
      continue;
    }
    const std::size_t n = subtasks.size();
    if (events.size() != n + 1) {
      fail(name + ": " + std::to_string(events.size()) + " events for " + std::to_string(n) + " subtasks");
      continue;
    }
    auto path_pose = [&](std::size_t k, bool last) {
      const auto& p = last ? subtasks[k].at("path").back() : subtasks[k].at("path").front();
      return geometry::Pose2{p.at(0), p.at(1), p.at(2)};
    };
    // Who holds the payload, from when.
    std::string holder;
    double held_from = 0.0;
    for (std::size_t k = 0; k <= n; ++k) {
      const auto& e = events[k];
      const std::string kind = k == 0 ? "pickup" : (k == n ? "dropoff" : "handoff");
      const std::string where = name + " event " + std::to_string(k);
      if (e.at("event") != kind) {
        fail(where + ": expected " + kind);
        break;
      }
      const std::string robot = e.at("robot");
      const double t = e.at("time");
      if (!trajectories.count(robot)) {
        fail(where + ": unknown robot");
        break;
      }
      if (k == 0) {
        if (robot != subtasks[0].at("robot")) fail(where + ": picked up by the wrong robot");
        // Not before the payload is released.
        for (const auto& scenario_task : s.tasks)
          if (scenario_task.name == name && t < scenario_task.release - eps)
            fail(where + ": picked up at " + std::to_string(t) + " s, before its release at " +
                 std::to_string(scenario_task.release) + " s");
        if (!same_pose(pose_at(trajectories[robot], t), path_pose(0, false))) fail(where + ": not at the pickup pose");
        holder = robot;
        held_from = t;
        continue;
      }
      if (robot != holder) fail(where + ": " + robot + " hands on a payload it does not hold");
      // While holding it, the robot drove the subtask's path, waiting at most.
      const auto& tr = trajectories[robot];
      std::vector<geometry::Pose2> visited;
      for (const auto& p : tr)
        if (p.t >= held_from - eps && p.t <= t + eps && (visited.empty() || !same_pose(visited.back(), p.pose)))
          visited.push_back(p.pose);
      // Consecutive equal poses (two vertices at one pose) are no motion.
      std::vector<geometry::Pose2> path;
      for (const auto& q : subtasks[k - 1].at("path")) {
        const geometry::Pose2 pose{q.at(0), q.at(1), q.at(2)};
        if (path.empty() || !same_pose(path.back(), pose)) path.push_back(pose);
      }
      // The path's poses in order; between two of them, only poses on the
      // straight motion from one to the next (a robot that stopped on the way).
      std::size_t reached = 0;
      bool same = true;
      for (const auto& v : visited) {
        if (reached < path.size() && same_pose(v, path[reached])) {
          ++reached;
        } else if (reached == 0 || reached == path.size() || !on_motion(path[reached - 1], path[reached], v)) {
          same = false;
          break;
        }
      }
      same = same && reached == path.size();
      if (!same) {
        std::string seen;
        for (const auto& v : visited) seen += " " + geometry::to_string(v);
        fail(where + ": " + robot + " did not drive subtask " + std::to_string(k - 1) + "'s path (" +
             std::to_string(path.size()) + " poses) while holding it, but" + seen +
             " from t = " + std::to_string(held_from) + " to " + std::to_string(t));
      }
      if (!same_pose(pose_at(tr, t), path_pose(k - 1, true))) fail(where + ": not at the end of its subtask");
      if (k == n) break;
      const std::string to = e.at("to");
      if (to != subtasks[k].at("robot")) fail(where + ": hands over to the wrong robot");
      if (e.at("placement") != subtasks[k - 1].at("handoff").at("placement")) fail(where + ": at the wrong placement");
      const double w = e.at("duration");
      if (std::abs(w - subtasks[k - 1].at("handoff").at("cost").get<double>()) > eps) fail(where + ": wrong duration");
      if (!trajectories.count(to)) {
        fail(where + ": unknown receiver");
        break;
      }
      // Both stand at their interaction poses for the whole hand-off.
      for (const double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        if (!same_pose(pose_at(tr, t + f * w), path_pose(k - 1, true)))
          fail(where + ": the giver moves during the hand-off");
        if (!same_pose(pose_at(trajectories[to], t + f * w), path_pose(k, false)))
          fail(where + ": the receiver is not at its interaction pose during the hand-off");
      }
      holder = to;
      held_from = t + w;
    }
  }
}

}  // namespace itplan::test
