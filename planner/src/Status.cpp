#include <itplan/planner/Methods.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/planner/Status.hpp>

namespace itplan::planner {

const char* to_string(Status status) {
  switch (status) {
    case Status::solved:
      return "solved";
    case Status::infeasible:
      return "infeasible";
    case Status::unscheduled:
      return "unscheduled";
    case Status::timeout:
      return "timeout";
    case Status::cancelled:
      return "cancelled";
    case Status::pending:
      return "pending";
    case Status::stranded:
      return "stranded";
  }
  return "unknown";
}

Status status_of(core::StopReason reason) {
  return reason == core::StopReason::cancelled ? Status::cancelled : Status::timeout;
}

const char* to_string(Method method) { return method_info(method).name.c_str(); }

std::optional<Method> method_from_string(const std::string& name) {
  const MethodInfo* m = find_method(name);
  return m ? std::optional<Method>(m->method) : std::nullopt;
}

TaskPlan unplanned_task(int task, const std::string& name, Status status) {
  const char* why = status == Status::cancelled ? "the query was cancelled" : "the time limit ran out";
  TaskPlan unplanned;
  unplanned.task = task;
  unplanned.status = status;
  unplanned.message = "task '" + name + "': " + why + " before it was planned";
  return unplanned;
}

void mark_unplanned(PlanResult& result, std::size_t from, Status status) {
  for (std::size_t j = from; j < result.queried.size(); ++j)
    result.tasks.push_back(unplanned_task(static_cast<int>(j), result.queried[j].name, status));
  result.status = status;
}

}  // namespace itplan::planner
