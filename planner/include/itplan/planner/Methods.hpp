// The methods a Planner can plan with, each with the parameters it reads,
// declared once (in the spirit of OMPL's ParamSet): `--method` and `--param`
// on the command line, `itplan methods`, the bench and the OMPL benchmark
// log all list what is registered here.
#pragma once

#include <itplan/planner/Status.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace itplan::planner {

// A planner setting a method reads, named by its scenario key under `planner:`.
struct MethodParam {
  std::string name;         // "samples", "improvement.iterations"
  std::string kind;         // "integer", "real", "boolean" or "choice"
  std::string range;        // what a value may be: "1 to 1000", "astar | dijkstra"
  std::string description;  // one line
  // The value in the settings, as text a scenario file would hold.
  std::string (*get)(const scenario::PlannerSettings&);
  // Sets it from text; throws UsageError saying what was expected.
  void (*set)(scenario::PlannerSettings&, std::string_view value);
};

struct MethodInfo {
  Method method;
  std::string name;                  // as files and the command line write it
  std::vector<std::string> aliases;  // other names the command line takes
  std::string summary;
  std::vector<MethodParam> params;
};

// Every method, Interaction Templates first.
const std::vector<MethodInfo>& registered_methods();
// By name or alias; nullptr for another name.
const MethodInfo* find_method(std::string_view name);
const MethodInfo& method_info(Method method);
// The parameter of that name, or nullptr.
const MethodParam* find_param(const MethodInfo& method, std::string_view name);
// Applies "NAME=VALUE" as the method declares NAME; throws UsageError naming
// the method's parameters when it has no such one, or the range when the value
// is out of it.
void set_param(const MethodInfo& method, scenario::PlannerSettings& settings, std::string_view assignment);

}  // namespace itplan::planner
