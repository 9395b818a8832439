// The plan checker's step rules, shared by its two halves (PlanChecker.cpp,
// ScheduleChecker.cpp).
#pragma once

#include <itplan/geometry/AgentType.hpp>
#include <itplan/geometry/Pose2.hpp>

#include <string>

namespace itplan::test {

// The same pose to within a micrometre and a microradian.
bool same_pose(const geometry::Pose2& a, const geometry::Pose2& b);
// What is wrong with one step of a car's written path or trajectory, from q
// to p: it must move along its heading (forward; or backward for
// Reeds-Shepp), as the chord of an arc no tighter than the turning radius;
// empty when nothing is. Holonomic types have no such rule.
std::string car_step_problem(const geometry::AgentType& type, const geometry::Pose2& q, const geometry::Pose2& p);
// A written step's duration: the arc (or line) through both poses at the type's speeds.
double step_duration(const geometry::AgentType& type, const geometry::Pose2& q, const geometry::Pose2& p);

}  // namespace itplan::test
