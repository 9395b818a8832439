// Outcomes of planning, as values (misuse and bad input are exceptions,
// itplan/Error.hpp), and the method a query plans with.
#pragma once

#include <itplan/core/StopCondition.hpp>

#include <optional>
#include <string>

namespace itplan::planner {

// plan.json's "status": solved; infeasible (proven: no task flow in the
// roadmap, or no robot of a needed type can reach it); unscheduled (a flow
// and robots exist, but no collision-free schedule was found within the
// coordinator's limits); timeout (the time limit ran out first); cancelled
// (the caller's CancelToken was raised; never written by the command line);
// pending (a session's task planned but not begun by the clock: in its
// history, where only what has begun is committed; never in a batch plan);
// stranded (a session's payload on a robot down for good: TaskPlan::stranded).
enum class Status { solved, infeasible, unscheduled, timeout, cancelled, pending, stranded };
const char* to_string(Status status);
// The status of work a stop condition cut short.
Status status_of(core::StopReason reason);

// How each task's flow and robots are found: one search of the combined
// roadmap and an auction (Interaction Templates), or the FFRob-style
// task-and-motion planner the report compares with.
// `ffrob`: the FFRob-style task-and-motion baseline, named "tmp" in files and on the command line.
enum class Method { it, ffrob };
const char* to_string(Method method);
// "it", and "tmp" or its alias "ffrob"; nothing for another name.
std::optional<Method> method_from_string(const std::string& name);

}  // namespace itplan::planner
