// What the Python module shows of a scenario and a plan as Python objects:
// agent types and placements as dictionaries with the scenario file's keys,
// the world for itplan.plot, trajectories sampled in time.
#pragma once

#include <itplan/scenario/Scenario.hpp>
#include <itplan/schedule/Schedule.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>

namespace itplan::python {

// name -> {terrain, footprint, speed, angular_speed, kinematics}, in the
// scenario's order; footprint and kinematics as section 1 of docs/formats.md writes them.
pybind11::dict agent_types_of(const scenario::Scenario& s);
// Each placement: {template, pose: (x, y, theta) or None, auto: {count, between} or None}.
pybind11::list placements_of(const scenario::Scenario& s);
// What itplan.plot draws, in the colours of plan.svg: bounds, the default
// terrain, terrain regions (kind, colour, polygon, holes) in painting order,
// obstacles; agent types in the scenario's order (name, colour, outline of
// the footprint at the origin), robots (name, type, start), placements
// with a pose, and `tasks` (name, letter, colour, start, goal, radius).
pybind11::dict scene_of(const scenario::Scenario& s, const std::vector<scenario::Task>& tasks);

// The trajectory's points (n, 4: t, x, y, theta); with `dt`, its poses at
// 0, dt, 2 dt, ... and at `until` (the robot standing before its first
// point and after its last). Raises ValueError for a dt that is not a
// positive number or that would give more than 10^8 samples.
pybind11::array_t<double> trajectory_array(const schedule::Trajectory& trajectory, std::optional<double> dt,
                                           double until);
// The latest time of any robot's trajectory or event: where sampled trajectories end.
double horizon_of(const schedule::Schedule& schedule);

}  // namespace itplan::python
