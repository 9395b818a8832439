// A planned scenario executed under faults, and what the independent
// checker says of the executed history (plan.json of actual times).
#pragma once

#include "support/Planning.hpp"

#include <itplan/execution/Executor.hpp>
#include <itplan/io/ExecutionJson.hpp>

namespace itplan::test {

inline std::vector<schedule::Mover> movers_of_plan(const Planned& p) {
  return schedule::movers_of(p.loaded.scenario.agent_types, robots_of(p.loaded.scenario).types);
}

inline execution::ExecutionGraph graph_of(const Planned& p) {
  return execution::execution_graph(p.result.schedule, movers_of_plan(p), p.result.stats.schedule_time_step);
}

struct Executed {
  execution::Execution run;
  nlohmann::json json;
  CheckReport check;
};

inline Executed execute_plan(const Planned& p, const execution::ExecutionGraph& graph, const execution::Faults& faults,
                             std::uint64_t seed, execution::Policy policy = execution::Policy::keep) {
  Executed e;
  e.run = execution::execute(p.result.schedule, graph, faults, seed, policy);
  e.json = nlohmann::json::parse(io::executed_plan_json(p.text, p.loaded.scenario, graph, e.run));
  e.check = check_plan(p.loaded.scenario, p.loaded.free_spaces, e.json);
  return e;
}

}  // namespace itplan::test
