#include "Execution.hpp"

#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/io/PlanRecord.hpp>
#include <itplan/run/Execute.hpp>

#include <cmath>

namespace py = pybind11;

namespace itplan::python {
namespace {

// A fault as its command-line text: tuples joined with the separators the options use.
std::string fault_text(const py::handle& fault, const char* first, const char* rest) {
  if (py::isinstance<py::str>(fault)) return fault.cast<std::string>();
  const auto items = fault.cast<py::sequence>();
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i == 1 ? first : rest;
    const py::handle item = items[i];
    out += py::isinstance<py::str>(item) ? item.cast<std::string>() : core::exact_text(item.cast<double>());
  }
  return out;
}

py::object time_or_none(double t) { return std::isfinite(t) ? py::object(py::float_(t)) : py::object(py::none()); }

}  // namespace

py::dict execute_planned(const PlannedScenario& planned, const py::object& delays, const py::list& breakdowns,
                         const py::list& closures, const std::string& policy, std::optional<std::uint64_t> seed) {
  const scenario::Scenario& s = planned.scenario;
  std::vector<std::string> robots;
  for (const auto& r : s.robots) robots.push_back(r.name);
  run::ExecuteRequest request;
  request.policy = policy;
  request.seed = seed.value_or(planned.seed);
  std::string which = "delays";
  try {
    if (!delays.is_none()) request.faults.delays = execution::parse_delays(fault_text(delays, ":", ":"));
    which = "breakdowns";
    for (const auto& b : breakdowns)
      request.faults.breakdowns.push_back(execution::parse_breakdown(fault_text(b, "@", ":"), robots));
    which = "closures";
    for (const auto& c : closures)
      request.faults.closures.push_back(
          execution::parse_closure(fault_text(c, "@", ":"), static_cast<int>(s.placements.size())));
    which = "policy";
    if (policy == "replan")
      throw UsageError(
          "'replan' plans again with the online session, which Plan.execute has not: tell an itplan.Session "
          "(robot_down, close, report), or run `itplan execute --policy replan`");
    const io::PlanRecord record = io::read_plan_record(s, planned.json, "plan.json");
    const run::ExecutedPlan executed = run::execute_plan(s, planned.json, record, request);
    const py::object loads = py::module_::import("json").attr("loads");
    py::list faults;
    for (const auto& f : executed.run.faults) {
      py::dict row;
      row["robot"] = f.robot >= 0 ? py::object(py::str(s.robots[f.robot].name)) : py::object(py::none());
      row["kind"] = execution::to_string(f.kind);
      row["start"] = f.start;
      row["end"] = time_or_none(f.end);
      row["where"] = f.kind == execution::FaultKind::closure ? py::object(py::int_(f.placement))
                                                             : py::object(py::make_tuple(f.where.x, f.where.y));
      faults.append(row);
    }
    py::dict out;
    out["summary"] = loads(executed.summary_json);
    out["history"] = loads(executed.plan_json);
    out["faults"] = faults;
    return out;
  } catch (const UsageError& e) {
    throw py::value_error(which + ": " + e.what());
  } catch (const py::cast_error&) {
    throw py::value_error(which + ": expected a string or a tuple of numbers (a robot's name first)");
  }
}

}  // namespace itplan::python
