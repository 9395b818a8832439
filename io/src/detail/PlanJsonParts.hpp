// The parts of plan.json that its writers share (PlanJson.cpp, ExecutionJson.cpp).
#pragma once

#include <itplan/execution/Faults.hpp>
#include <itplan/scenario/Scenario.hpp>
#include <itplan/schedule/Schedule.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace itplan::io::detail {

// Keys in the order docs/formats.md lists them.
using json = nlohmann::ordered_json;

// plan.json's "schedule"; events name their tasks by `task_names` (by task index).
json schedule_json(const scenario::Scenario& s, const schedule::Schedule& schedule,
                   const std::vector<std::string>& task_names);

// plan.json's "faults" (docs/formats.md section 11): each robot's delays and
// breakdowns (`end` null for good) with where it stood, and each closure.
json faults_json(const scenario::Scenario& s, const std::vector<execution::FaultRecord>& faults);

// The file's text: two spaces an indent, each list of numbers on one line.
std::string plan_text(const json& plan);

}  // namespace itplan::io::detail
