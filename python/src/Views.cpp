#include "Views.hpp"

#include <itplan/geometry/Footprint.hpp>
#include <itplan/render/Picture.hpp>
#include <itplan/schedule/PlanFacts.hpp>

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace py = pybind11;

namespace itplan::python {
namespace {

py::list points_of(const geometry::Polygon& polygon) {
  py::list out;
  for (const auto& q : polygon) out.append(py::make_tuple(q.x(), q.y()));
  return out;
}

py::dict footprint_of(const geometry::Footprint& f) {
  py::dict out;
  if (const auto* box = std::get_if<geometry::BoxFootprint>(&f))
    out["box"] = py::make_tuple(box->length, box->width);
  else if (const auto* circle = std::get_if<geometry::CircleFootprint>(&f))
    out["circle"] = circle->radius;
  else
    out["polygon"] = points_of(std::get<geometry::PolygonFootprint>(f).points);
  return out;
}

// The footprint's outline at the origin; a circle as a 32-gon.
geometry::Polygon outline_of(const geometry::Footprint& f) {
  const auto* circle = std::get_if<geometry::CircleFootprint>(&f);
  if (!circle) return geometry::world_vertices(f, geometry::Pose2{});
  return geometry::regular_polygon({0.0, 0.0}, circle->radius, 32);
}

py::tuple pose_of(const geometry::Pose2& p) { return py::make_tuple(p.x, p.y, p.theta); }

}  // namespace

py::dict agent_types_of(const scenario::Scenario& s) {
  py::dict out;
  for (const auto& t : s.agent_types) {
    py::dict type;
    type["terrain"] = t.terrain;
    type["footprint"] = footprint_of(t.footprint);
    type["speed"] = t.speed;
    type["angular_speed"] = t.angular_speed;
    py::dict kinematics;
    kinematics["model"] = geometry::to_string(t.kinematics.model);
    if (!t.holonomic()) kinematics["turning_radius"] = t.kinematics.turning_radius;
    type["kinematics"] = kinematics;
    out[py::str(t.name)] = type;
  }
  return out;
}

py::list placements_of(const scenario::Scenario& s) {
  py::list out;
  for (const auto& p : s.placements) {
    py::dict placement;
    placement["template"] = p.template_name;
    placement["pose"] = p.pose ? py::object(pose_of(*p.pose)) : py::none();
    if (p.automatic) {
      py::dict automatic;
      automatic["count"] = p.automatic->count;
      automatic["between"] = py::make_tuple(p.automatic->between[0], p.automatic->between[1]);
      placement["auto"] = automatic;
    } else {
      placement["auto"] = py::none();
    }
    out.append(placement);
  }
  return out;
}

py::dict scene_of(const scenario::Scenario& s, const std::vector<scenario::Task>& tasks) {
  const auto& w = s.world;
  py::list terrain, obstacles, types, robots, placements, task_list;
  for (const auto& r : w.terrain) {
    py::list holes;
    for (const auto& h : r.holes) holes.append(points_of(h));
    py::dict region;
    region["kind"] = r.kind;
    region["colour"] = render::terrain_colour_hex(s, r.kind);
    region["polygon"] = points_of(r.polygon);
    region["holes"] = holes;
    terrain.append(region);
  }
  for (const auto& o : w.obstacles) obstacles.append(points_of(o.polygon));
  for (std::size_t t = 0; t < s.agent_types.size(); ++t) {
    py::dict type;
    type["name"] = s.agent_types[t].name;
    type["colour"] = render::type_colour_hex(t);
    type["outline"] = points_of(outline_of(s.agent_types[t].footprint));
    types.append(type);
  }
  for (const auto& r : s.robots) {
    py::dict robot;
    robot["name"] = r.name;
    robot["type"] = r.type;
    robot["start"] = pose_of(r.start);
    robots.append(robot);
  }
  for (const auto& p : s.placements)
    if (p.pose) {
      py::dict placement;
      placement["template"] = p.template_name;
      placement["pose"] = pose_of(*p.pose);
      placements.append(placement);
    }
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    py::dict task;
    task["name"] = tasks[k].name;
    task["letter"] = render::task_letter(k);
    task["colour"] = render::task_colour_hex(k);
    task["start"] = py::make_tuple(tasks[k].start.x(), tasks[k].start.y());
    task["goal"] = py::make_tuple(tasks[k].goal.x(), tasks[k].goal.y());
    task["radius"] = tasks[k].radius;
    task_list.append(task);
  }
  py::dict out;
  out["bounds"] = py::make_tuple(w.bounds.xmin, w.bounds.ymin, w.bounds.xmax, w.bounds.ymax);
  out["default_terrain"] = w.default_terrain;
  out["default_colour"] = render::terrain_colour_hex(s, w.default_terrain);
  out["terrain"] = terrain;
  out["obstacles"] = obstacles;
  out["obstacle_colour"] = render::obstacle_colour_hex();
  out["handoff_colour"] = render::handoff_colour_hex();
  out["agent_types"] = types;
  out["robots"] = robots;
  out["placements"] = placements;
  out["tasks"] = task_list;
  return out;
}

double horizon_of(const schedule::Schedule& schedule) { return schedule::horizon(schedule); }

py::array_t<double> trajectory_array(const schedule::Trajectory& trajectory, std::optional<double> dt, double until) {
  constexpr double kMaxSamples = 1e8;  // 3.2 GB of doubles: a dt that small is a mistake
  std::vector<schedule::TimedPose> rows;
  if (!dt) {
    rows = trajectory.points();
  } else {
    if (!(*dt > 0) || !std::isfinite(*dt)) throw py::value_error("dt must be a positive number of seconds");
    if (!(until / *dt < kMaxSamples)) throw py::value_error("dt is too small: over 10^8 samples until the plan's end");
    if (!trajectory.empty())
      for (const double t : schedule::sample_times(until, *dt)) rows.push_back({t, trajectory.at(t)});
  }
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(4)});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    a(k, 0) = rows[k].t;
    a(k, 1) = rows[k].pose.x;
    a(k, 2) = rows[k].pose.y;
    a(k, 3) = rows[k].pose.theta;
  }
  return out;
}

}  // namespace itplan::python
